//! A global allocator that asks Linux for transparent huge pages (2 MiB) on large blocks.
//!
//! A sparse LDLᵀ writes its factor (180 MB on the medium Bo 105 mesh, 6.4 GB on the paper's)
//! into freshly allocated memory; with 4 KiB pages every 4 KiB of it costs a page fault and a
//! page clear in the kernel, and a sweep factorizes two or three times per speed. Where the
//! system leaves transparent huge pages to the program (`/sys/kernel/mm/transparent_hugepage/
//! enabled` = `madvise`, the Debian default), `madvise(MADV_HUGEPAGE)` on a block turns its
//! faults into one per 2 MiB. Measured on the medium mesh (2-core box, interleaved runs,
//! benches/results/campbell-sweep.md): the 8-speed FE Campbell sweep 17-24 % faster, one
//! rotating modal solve 2-21 % (noisy), frequencies bit for bit the same.
//!
//! [`HugePageAllocator`] is the system allocator plus that advice for blocks of at least
//! [`HUGE_PAGE_THRESHOLD`] bytes; smaller blocks, other systems and a refused advice are
//! plain system allocations. The `rotorfe` binary installs it; a library user opts in with
//!
//! ```
//! #[global_allocator]
//! static ALLOCATOR: fe_eigen::huge_pages::HugePageAllocator =
//!     fe_eigen::huge_pages::HugePageAllocator;
//! # fn main() { let v = vec![0.0f64; 1 << 20]; assert_eq!(v[12345], 0.0); }
//! ```

use std::alloc::{GlobalAlloc, Layout, System};

/// Blocks of at least this many bytes are advised to use huge pages: 4 MiB, two huge pages,
/// so that the advice covers at least one whole aligned huge page of every such block.
pub const HUGE_PAGE_THRESHOLD: usize = 4 << 20;

/// The system allocator with `madvise(MADV_HUGEPAGE)` on blocks of at least
/// [`HUGE_PAGE_THRESHOLD`] bytes (Linux; elsewhere exactly the system allocator).
#[derive(Debug, Clone, Copy, Default)]
pub struct HugePageAllocator;

/// Advises the whole 2 MiB pages inside `[ptr, ptr + size)`; advice only (errors ignored:
/// the block stays a valid ordinary allocation).
#[cfg(target_os = "linux")]
fn advise(ptr: *mut u8, size: usize) {
    const HUGE: usize = 2 << 20;
    if ptr.is_null() || size < HUGE_PAGE_THRESHOLD {
        return;
    }
    let start = (ptr as usize).div_ceil(HUGE) * HUGE;
    let end = (ptr as usize + size) / HUGE * HUGE;
    if end > start {
        // SAFETY: [start, end) lies inside the block just handed out by the system allocator,
        // and MADV_HUGEPAGE changes neither its contents nor its validity.
        unsafe {
            libc::madvise(start as *mut libc::c_void, end - start, libc::MADV_HUGEPAGE);
        }
    }
}

#[cfg(not(target_os = "linux"))]
fn advise(_ptr: *mut u8, _size: usize) {}

// SAFETY: every method forwards to `System` with the same arguments and returns its result;
// `advise` only adds a hint on memory the block owns.
unsafe impl GlobalAlloc for HugePageAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's contract for `layout` is passed on unchanged.
        let p = unsafe { System.alloc(layout) };
        advise(p, layout.size());
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: as for `alloc`.
        let p = unsafe { System.alloc_zeroed(layout) };
        advise(p, layout.size());
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `System` with this layout (every block of this allocator does).
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: as for `dealloc`; the caller guarantees `new_size` is valid for `layout`.
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        advise(p, new_size);
        p
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Blocks from the allocator hold what is written and are zeroed when asked, on both
    /// sides of the threshold and after growing past it (a hint must never change contents).
    #[test]
    fn blocks_behave_like_system_blocks() {
        let a = HugePageAllocator;
        for size in [
            64,
            HUGE_PAGE_THRESHOLD - 8,
            HUGE_PAGE_THRESHOLD,
            3 * HUGE_PAGE_THRESHOLD + 5,
        ] {
            let layout = Layout::from_size_align(size, 64).unwrap();
            unsafe {
                let z = a.alloc_zeroed(layout);
                assert!(!z.is_null());
                assert!((0..size).step_by(4093).all(|i| *z.add(i) == 0));
                for i in (0..size).step_by(4093) {
                    *z.add(i) = (i % 251) as u8;
                }
                let g = a.realloc(z, layout, 2 * size);
                assert!(!g.is_null());
                assert!(
                    (0..size)
                        .step_by(4093)
                        .all(|i| *g.add(i) == (i % 251) as u8)
                );
                a.dealloc(g, Layout::from_size_align(2 * size, 64).unwrap());
            }
        }
    }
}
