//! No runtime call allocates: a counting global allocator around 100,000
//! control steps of the 3-RPR and every closed-loop entry point of the
//! Stewart platform. It counts on the test's own thread only: the test
//! harness's threads allocate when they please.

use fixtures::stewart;
use fixtures::three_rpr as legs;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

use kinematics::DifferentialOptions;
use kinematics::control::{ControlOptions, Damping, JointState, Reference};
use kinematics::{Control, FkOptions, IkOptions, Kinematics, PlanarPose};
use legs::ThreeRpr;
use nalgebra::{SVector, Vector3};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Whether allocations on this thread are counted.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

/// Counts one allocation if this thread counts.
fn count() {
    if COUNTING.try_with(Cell::get).unwrap_or(false) {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
    }
}

// SAFETY: forwards every call to the system allocator unchanged; it only
// counts.
#[allow(unsafe_code)]
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: the caller upholds `GlobalAlloc::alloc`'s contract.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `alloc` above with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        // SAFETY: the caller upholds `GlobalAlloc::realloc`'s contract.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn no_runtime_call_allocates() {
    let params = legs::general_params();
    let seed = legs::general_seed();
    let options = ControlOptions {
        d_max: 0.05,
        damping: Damping::Adaptive {
            lambda_max: 0.05,
            epsilon: 0.1,
        },
        weights: ThreeRpr::task_weights(0.5),
        fk: FkOptions::default(),
    };
    let stewart_params = stewart::params();
    let stewart_target = stewart::pose([0.6, 0.4, 0.5, 0.7, 0.3, 0.5]);

    COUNTING.with(|c| c.set(true));
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    let ik = ThreeRpr::inverse_kinematics(
        &PlanarPose::new(1.5, 1.2, 0.3),
        &seed,
        &params,
        &IkOptions::default(),
    );
    let Ok(ik) = ik else { panic!("IK failed") };
    let mut q_c = ik.q_c;
    let mut state = JointState {
        q: ik.q_a,
        q_dot: Vector3::zeros(),
        q_ddot: Vector3::zeros(),
    };
    let dt = 0.002;
    let mut worst = 0.0f64;
    let Ok(mut tracker) = ThreeRpr::tracker(&state, &q_c, &params, &options.fk) else {
        panic!("tracker failed to start")
    };
    for k in 0..100_000 {
        let t = k as f64 * dt;
        let (s, c) = (t * 0.5).sin_cos();
        let reference = Reference {
            pose: PlanarPose::new(1.5 + 0.2 * c, 1.2 + 0.2 * s, 0.3),
            velocity: Vector3::new(-0.1 * s, 0.1 * c, 0.0),
            acceleration: Vector3::new(-0.05 * c, -0.05 * s, 0.0),
        };
        // N1 by the tracker, as a control loop calls it; every thousandth
        // cycle the whole step from a guess as well.
        if k % 1000 == 0 {
            let Ok(cold) = ThreeRpr::control_step(&reference, &state, &q_c, &params, &options)
            else {
                panic!("control step {k} failed")
            };
            q_c = cold.forward.fk.q_c;
        }
        let Ok(forward) = tracker.step(&state, &params, &options.fk) else {
            panic!("tracker step {k} failed")
        };
        let Ok(step) = ThreeRpr::control_step_after(&reference, forward, &options) else {
            panic!("control step {k} failed")
        };
        let q_dot = state.q_dot + step.correction.dq_dot + step.correction.dq * 20.0;
        state = JointState {
            q: state.q + q_dot * dt,
            q_dot,
            q_ddot: step.correction.dq_ddot,
        };
        let tau = ThreeRpr::torques(
            &step.forward.differential,
            &Vector3::repeat(1.0),
            &SVector::repeat(0.1),
        );
        worst = worst.max(step.unclamped_norm + tau.norm() * 0.0);
    }
    // Every closed-loop entry point of the Stewart platform, once each.
    let Ok(sik) = stewart::Stewart::inverse_kinematics(
        &stewart_target,
        &stewart::seed(),
        &stewart_params,
        &IkOptions::default(),
    ) else {
        panic!("Stewart IK failed")
    };
    let guess = stewart::Stewart::passive(&sik.q_c);
    let Ok(fk) = stewart::Stewart::forward_kinematics(
        &sik.q_a,
        &guess,
        &stewart_params,
        &FkOptions::default(),
    ) else {
        panic!("Stewart FK failed")
    };
    let Ok(d) = stewart::Stewart::differential(
        &fk.q_c,
        Some(&SVector::repeat(0.01)),
        &stewart_params,
        &DifferentialOptions::default(),
    ) else {
        panic!("Stewart J_c failed")
    };
    let margins = stewart::Stewart::singularities(&fk.q_c, &stewart_params);
    let stewart_state = JointState {
        q: sik.q_a,
        q_dot: SVector::repeat(0.01),
        q_ddot: SVector::zeros(),
    };
    let Ok(mut stewart_tracker) = stewart::Stewart::tracker(
        &stewart_state,
        &fk.q_c,
        &stewart_params,
        &FkOptions::default(),
    ) else {
        panic!("Stewart tracker failed to start")
    };
    let moved = JointState {
        q: sik.q_a.add_scalar(1e-4),
        ..stewart_state
    };
    let Ok(forward) = stewart_tracker.step(&moved, &stewart_params, &FkOptions::default()) else {
        panic!("Stewart tracker step failed")
    };
    let stewart_velocity = forward.state.velocity;
    let after = ALLOCATIONS.load(Ordering::Relaxed);
    COUNTING.with(|c| c.set(false));

    assert_eq!(
        after - before,
        0,
        "runtime calls allocated {} times",
        after - before
    );
    assert!(
        worst.is_finite()
            && d.jacobian.iter().all(|v| v.is_finite())
            && stewart_velocity.iter().all(|v| v.is_finite())
            && margins.type_two.sigma_min > 0.0
    );
}
