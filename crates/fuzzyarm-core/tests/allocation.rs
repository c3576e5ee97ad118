#![allow(unsafe_code)] // A counting global allocator is unsafe by its trait; nothing else here is.
//! The per-step loop performs no heap allocation: counted by a global allocator.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use fuzzyarm_core::config::Evaluation;
use fuzzyarm_core::control::ControllerKind;
use fuzzyarm_core::sim::Simulation;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicU64, Ordering};

struct Counting;

static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// One test function, so no other test thread allocates while this one counts.
#[test]
fn stepping_allocates_nothing() {
    // The planar arms, and the spatial ones (their conventional observer is beyond the limit).
    for preset in ["paper-friction", "three-link", "ur5", "panda"] {
        for evaluation in [Evaluation::Sampled, Evaluation::Continuous] {
            for kind in ControllerKind::ALL {
                let mut config = fuzzyarm_core::presets::load(preset).unwrap();
                if !config.controllers.contains(&kind) {
                    continue;
                }
                config.simulation.evaluation = evaluation;
                let mut simulation = Simulation::new(&config, kind).unwrap();
                simulation.step(10).unwrap(); // first steps outside the count
                let before = ALLOCATIONS.load(Ordering::SeqCst);
                // 2000 steps cross 200 recorder samples and the metrics windows' first step.
                simulation.step(2000).unwrap();
                let after = ALLOCATIONS.load(Ordering::SeqCst);
                assert_eq!(
                    after - before,
                    0,
                    "{preset} {kind} {evaluation:?}: {} allocations",
                    after - before
                );
            }
        }
    }
    // The counter works: an allocation is seen.
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    let v = std::hint::black_box(vec![1u8; 16]);
    assert!(ALLOCATIONS.load(Ordering::SeqCst) > before && v.len() == 16);
}
