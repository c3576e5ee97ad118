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
use std::cell::Cell;
use std::sync::atomic::{AtomicU64, Ordering};

struct Counting;

static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

thread_local! {
    /// Set on the stepping thread while it steps: the test harness's own threads may allocate
    /// meanwhile (seen once, on a loaded machine), and the step loop runs on one thread.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

fn count() {
    if COUNTING.try_with(Cell::get).unwrap_or(false) {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// One test function, so no other test thread allocates while this one counts.
#[test]
fn stepping_allocates_nothing() {
    // The planar arms, and the spatial ones (their conventional observer is beyond the limit),
    // one on a tool path.
    for preset in ["paper-friction", "three-link", "ur5", "panda", "ur5-circle"] {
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
                COUNTING.with(|counting| counting.set(true));
                let stepped = simulation.step(2000);
                COUNTING.with(|counting| counting.set(false));
                stepped.unwrap();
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
    COUNTING.with(|counting| counting.set(true));
    let v = std::hint::black_box(vec![1u8; 16]);
    COUNTING.with(|counting| counting.set(false));
    assert!(ALLOCATIONS.load(Ordering::SeqCst) > before && v.len() == 16);
}
