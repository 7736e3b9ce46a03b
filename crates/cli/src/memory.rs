//! The binary's allocator: mimalloc, and clingo's behaviour when memory runs out.
//!
//! aspire's grounder and solver allocate many small objects, and mimalloc measured more
//! than twice as fast as the system allocator on an agent step.
//! Libraries leave the choice to their embedder.
//!
//! When an allocation fails (the system is out of memory, or `ulimit -v` is reached),
//! Rust's default is to print `memory allocation of N bytes failed` and abort. clingo
//! instead reports `*** ERROR: (clingo): std::bad_alloc` on standard error and exits
//! with code 33, after what it had printed. [`Allocator`] forwards to mimalloc and, on
//! a failed allocation, does the same: it writes the message (without allocating) and
//! exits with 33, which flushes standard output, so the models printed so far are kept.
//! clingo goes on to print `UNKNOWN` and its summary; aspire cannot build them without
//! memory, so it stops after the message.
//!
//! The shim is the one place of aspire with `unsafe` code: `GlobalAlloc` is an unsafe
//! trait, and each method only forwards its arguments to mimalloc's implementation.

#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout};
use std::io::Write as _;
use std::sync::atomic::{AtomicBool, Ordering};

/// clingo's exit code when memory runs out.
pub const EXIT_MEMORY: i32 = 33;

/// mimalloc, exiting as clingo does when an allocation fails.
pub struct Allocator;

// SAFETY: every method forwards its arguments unchanged to `MiMalloc`'s implementation
// of the same method, whose contract is the one the caller agreed to; a null result
// never reaches the caller, because `out_of_memory` does not return.
unsafe impl GlobalAlloc for Allocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: see the impl.
        checked(unsafe { mimalloc::MiMalloc.alloc(layout) })
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: see the impl.
        checked(unsafe { mimalloc::MiMalloc.alloc_zeroed(layout) })
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: see the impl.
        unsafe { mimalloc::MiMalloc.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: see the impl.
        checked(unsafe { mimalloc::MiMalloc.realloc(ptr, layout, new_size) })
    }
}

#[inline(always)]
fn checked(ptr: *mut u8) -> *mut u8 {
    if ptr.is_null() {
        out_of_memory();
    }
    ptr
}

/// Set once memory ran out: a second failure while exiting aborts.
static OUT_OF_MEMORY: AtomicBool = AtomicBool::new(false);

#[cold]
#[inline(never)]
fn out_of_memory() -> ! {
    if OUT_OF_MEMORY.swap(true, Ordering::SeqCst) {
        std::process::abort();
    }
    // Standard error is unbuffered: this writes without allocating.
    let _ = std::io::stderr().write_all(b"*** ERROR: (aspire): std::bad_alloc\n");
    std::process::exit(EXIT_MEMORY)
}
