//! A counting global allocator: every `alloc`, `alloc_zeroed` and `realloc` adds one to a
//! per-thread counter, so a measurement on one thread is not disturbed by other threads (test
//! harness threads included).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

thread_local! {
    static COUNT: Cell<u64> = const { Cell::new(0) };
}

/// The allocator (installed by `lib.rs` for every binary and test of the crate).
pub struct Counting;

#[inline]
fn bump() {
    // `try_with`: the slot may already be gone while a thread is being torn down.
    let _ = COUNT.try_with(|c| c.set(c.get() + 1));
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        bump();
        System.alloc(layout)
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        bump();
        System.alloc_zeroed(layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        bump();
        System.realloc(ptr, layout, new_size)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
}

/// Allocations made so far by the calling thread.
pub fn count() -> u64 {
    COUNT.with(|c| c.get())
}

/// Allocations the calling thread makes while running `f`, and its result.
pub fn counting<T>(f: impl FnOnce() -> T) -> (u64, T) {
    let before = count();
    let r = f();
    (count() - before, r)
}
