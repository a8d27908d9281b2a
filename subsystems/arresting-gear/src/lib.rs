//! MK7-3 arresting gear: purchase cables, reeving, hydraulic engine, sheave and anchor dampers (work in progress).
