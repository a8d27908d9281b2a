//! Deck pendant, wire rope supports and the cable contacts (hook, tire, deck) coupled to the arresting gear (work in progress).
