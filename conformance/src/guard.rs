//! Buffers that end at a PROT_NONE guard page (a read past the end of a serialized FMU state
//! crashes the test instead of going unnoticed), and the tests' random numbers.

use crate::{FmuState, Importer};

/// A read-only mapping whose last byte is followed by a PROT_NONE page.
pub struct Guarded {
    base: *mut u8,
    len: usize,
    /// Pages of data before the guard page.
    pub data_pages: usize,
}

extern "C" {
    fn mmap(addr: *mut u8, len: usize, prot: i32, flags: i32, fd: i32, off: i64) -> *mut u8;
    fn mprotect(addr: *mut u8, len: usize, prot: i32) -> i32;
    fn munmap(addr: *mut u8, len: usize) -> i32;
}
const PROT_NONE: i32 = 0;
const PROT_READ: i32 = 1;
const PROT_WRITE: i32 = 2;
const MAP_PRIVATE: i32 = 2;
const MAP_ANONYMOUS: i32 = 0x20;
/// The page size of x86_64 Linux.
pub const PAGE: usize = 4096;

impl Guarded {
    /// Room for `max` bytes before the guard page.
    pub fn new(max: usize) -> Guarded {
        let data_pages = max.div_ceil(PAGE).max(1);
        let len = (data_pages + 1) * PAGE;
        let base = unsafe {
            mmap(
                std::ptr::null_mut(),
                len,
                PROT_READ | PROT_WRITE,
                MAP_PRIVATE | MAP_ANONYMOUS,
                -1,
                0,
            )
        };
        assert!(!base.is_null() && base as isize != -1, "mmap failed");
        let rc = unsafe { mprotect(base.add(data_pages * PAGE), PAGE, PROT_NONE) };
        assert_eq!(rc, 0);
        Guarded {
            base,
            len,
            data_pages,
        }
    }
    /// Copies `bytes` so that they end right at the guard page; returns their address.
    pub fn place(&self, bytes: &[u8]) -> *const u8 {
        assert!(bytes.len() <= self.data_pages * PAGE);
        unsafe {
            let end = self.base.add(self.data_pages * PAGE);
            let p = end.sub(bytes.len());
            std::ptr::copy_nonoverlapping(bytes.as_ptr(), p, bytes.len());
            p
        }
    }
}

impl Drop for Guarded {
    fn drop(&mut self) {
        unsafe { munmap(self.base, self.len) };
    }
}

/// Deserializes `bytes` placed against the guard page of `g` (an instance of either edition).
pub fn deserialize_guarded<I: Importer>(inst: &I, g: &Guarded, bytes: &[u8]) -> (i32, FmuState) {
    let p = g.place(bytes);
    // SAFETY: `p` points to `bytes.len()` readable bytes.
    unsafe { inst.deserialize_raw(p, bytes.len()) }
}

/// A small deterministic random number generator (xorshift64).
pub struct XorShift(pub u64);
impl XorShift {
    #[allow(clippy::should_implement_trait)]
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
}
