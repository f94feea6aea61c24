//! Proves that no algorithm allocates once `Data` exists: a counting global allocator wraps
//! the system one, and every algorithm runs on every test robot between two reads of the
//! counter.

mod common;

use nalgebra::Vector6;
use neurobarrier_robot_model::{
    Data, coriolis_matrix, crba, forward_dynamics, forward_dynamics_aba, forward_dynamics_cholesky,
    forward_dynamics_with_forces, forward_kinematics, frame_jacobian, generalized_gravity,
    kinetic_energy, nonlinear_effects, potential_energy, rnea, rnea_with_forces,
};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// The workspace denies unsafe code, but GlobalAlloc is an unsafe trait: this test file opts
// out locally, delegating every call unchanged to the system allocator.
#[allow(unsafe_code)]
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc_zeroed(layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn the_counter_sees_allocations() {
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    let v: Vec<u64> = std::hint::black_box(Vec::with_capacity(16));
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    assert!(v.capacity() >= 16);
    assert!(after > before);
}

#[test]
fn no_algorithm_allocates_after_data_new() {
    for (name, model) in common::all_models() {
        let n = model.nv();
        let mut r = common::rng(42);
        let q = common::random_vec(&mut r, n, 1.0);
        let v = common::random_vec(&mut r, n, 1.0);
        let a = common::random_vec(&mut r, n, 1.0);
        let last = model.link_id(model.link_names().last().unwrap()).unwrap();
        let fext = [(last, Vector6::new(1.0, 2.0, 3.0, 0.1, 0.2, 0.3))];
        let mut data = Data::new(&model);
        let before = ALLOCATIONS.load(Ordering::SeqCst);
        let mut sink = 0.0;
        for _ in 0..3 {
            forward_kinematics(&model, &mut data, &q);
            sink += data.placement(last).translation.vector.x;
            sink += frame_jacobian(&model, &mut data, &q, last)[(0, 0)];
            sink += rnea(&model, &mut data, &q, &v, &a)[0];
            sink += rnea_with_forces(&model, &mut data, &q, &v, &a, &fext)[0];
            sink += crba(&model, &mut data, &q)[(0, 0)];
            sink += nonlinear_effects(&model, &mut data, &q, &v)[0];
            sink += generalized_gravity(&model, &mut data, &q)[0];
            sink += coriolis_matrix(&model, &mut data, &q, &v)[(0, 0)];
            sink += forward_dynamics(&model, &mut data, &q, &v, &a)[0];
            sink += forward_dynamics_aba(&model, &mut data, &q, &v, &a)[0];
            sink += forward_dynamics_with_forces(&model, &mut data, &q, &v, &a, &fext)[0];
            sink += forward_dynamics_cholesky(&model, &mut data, &q, &v, &a)[0];
            sink += kinetic_energy(&model, &mut data, &q, &v);
            sink += potential_energy(&model, &mut data, &q);
        }
        let after = ALLOCATIONS.load(Ordering::SeqCst);
        assert!(sink.is_finite());
        assert_eq!(
            after - before,
            0,
            "{name}: {} allocations in the hot path",
            after - before
        );
    }
}
