//! Counts the heap allocations a library makes, so a test or a benchmark can
//! tell that a unit's step allocates nothing.
//!
//! [`crate::export_fmu!`] installs [`CountingAllocator`] as the global
//! allocator of every unit's cdylib and exports the count through the
//! non-FMI symbol `tailhook_allocation_count` (a third-party FMU has none;
//! the importer treats it as optional). Each library links its own copy of
//! this crate, so each keeps its own count: all instances of one plugin
//! share it. A binary that wants its own count installs the allocator too.
//!
//! The cost is one relaxed atomic increment per allocation, nothing per
//! free, and nothing at all on a path that does not allocate, which is the
//! path it exists to check.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicU64, Ordering};

/// Allocations (alloc, alloc_zeroed and realloc calls) since the library
/// was loaded.
static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

/// The system allocator, counting the calls that take memory.
pub struct CountingAllocator;

// SAFETY: every call is forwarded unchanged to `System`, which upholds the
// GlobalAlloc contract; the counter has no effect on the memory returned.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

/// Allocations this copy of the crate has counted (0 where
/// [`CountingAllocator`] is not the global allocator).
pub fn allocation_count() -> u64 {
    ALLOCATIONS.load(Ordering::Relaxed)
}
