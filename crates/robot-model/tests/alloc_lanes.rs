//! Proves that the lane-parallel ABA, gravity (also through `place_lanes`,
//! `place_gravity_lanes`, `aba_placed`, `gravity_placed`) and mass matrix allocate nothing
//! once `LaneData` exists, with both kernels (AVX2 where the CPU has it, and the portable
//! one): the counting global allocator of `neurobarrier-alloc-count` counts this thread's
//! allocations.

mod common;

use alloc_count::{Counting, CountingAllocator};
use neurobarrier_robot_model::lanes::{
    Lanes, aba_placed, gravity_placed, place_gravity_lanes, place_lanes,
};
use neurobarrier_robot_model::{
    Backend, LaneData, LaneModel, aba_lanes, crba_lanes, gravity_lanes,
};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

#[test]
fn the_counter_sees_allocations() {
    let counting = Counting::arm();
    let v: Vec<u64> = std::hint::black_box(Vec::with_capacity(16));
    assert!(v.capacity() >= 16);
    assert_eq!(counting.count(), 1, "Vec::with_capacity is one allocation");
}

#[test]
fn lane_kernels_allocate_nothing_after_lane_data_new() {
    let panda = common::panda();
    let two = common::two_link();
    for model in [panda, two] {
        let n = model.nv();
        let lm = LaneModel::new([&model; 4]).unwrap();
        let link = model.link_at(model.num_links() - 1).unwrap();
        let mut r = common::rng(3);
        let x = |r: &mut _| -> Vec<Lanes> {
            let v = common::random_vec(r, 4 * n, 1.0);
            (0..n)
                .map(|i| std::array::from_fn(|l| v[4 * i + l]))
                .collect()
        };
        let (q, v, tau) = (x(&mut r), x(&mut r), x(&mut r));
        let f = [[1.0; 4], [-2.0; 4], [3.0; 4]];
        for backend in [Backend::Auto, Backend::Portable] {
            let mut data = LaneData::with_backend(&lm, backend);
            let counting = Counting::arm();
            let mut sink = 0.0;
            for _ in 0..3 {
                sink += aba_lanes(&lm, &mut data, &q, &v, &tau, Some((link, &f)))[0][0];
                sink += aba_lanes(&lm, &mut data, &q, &v, &tau, None)[0][1];
                sink += gravity_lanes(&lm, &mut data, &q)[0][2];
                place_lanes(&lm, &mut data, &q);
                sink += gravity_placed(&lm, &mut data)[0][3];
                sink += aba_placed(&lm, &mut data, &v, &tau, Some((link, &f)))[0][0];
                sink += place_gravity_lanes(&lm, &mut data, &q)[0][1];
                sink += aba_placed(&lm, &mut data, &v, &tau, None)[0][2];
            }
            let allocations = counting.count();
            drop(counting);
            assert!(sink.is_finite());
            assert_eq!(allocations, 0, "{backend:?}: {allocations} allocations");
        }
    }
}

#[test]
fn the_lane_mass_matrix_allocates_nothing_after_lane_data_new() {
    let panda = common::panda();
    // the branching tree too: its joints on different branches are never written
    for model in [panda, common::two_link(), common::tree()] {
        let n = model.nv();
        let lm = LaneModel::new([&model; 4]).unwrap();
        let mut r = common::rng(4);
        let v = common::random_vec(&mut r, 4 * n, 1.5);
        let q: Vec<Lanes> = (0..n)
            .map(|i| std::array::from_fn(|l| v[4 * i + l]))
            .collect();
        for backend in [Backend::Auto, Backend::Portable] {
            let mut data = LaneData::with_backend(&lm, backend);
            let counting = Counting::arm();
            let mut sink = 0.0;
            for _ in 0..3 {
                sink += crba_lanes(&lm, &mut data, &q)[n * n - 1][3];
                sink += data.mass_matrix()[0][0];
            }
            let allocations = counting.count();
            drop(counting);
            assert!(sink.is_finite() && sink > 0.0);
            assert_eq!(allocations, 0, "{backend:?}: {allocations} allocations");
        }
    }
}
