//! The speed profile along a path, the command limiter and its stale-input stop, and
//! Nav2's SpeedLimit message.

mod common;

use common::*;
use nalgebra::Point2;
use runtime::command::{CommandLimiter, Platform, SpeedLimitMsg, Twist, DEFAULT_TIMEOUT_S, MIN_SENT_LIMIT};
use runtime::frame::{Frame, FrameObject, GridSource};
use runtime::grid::{Grid, GridSpec};
use runtime::profile::{speed_profile, Lookahead, ProfileConfig, ProfileError};
use runtime::program::{Kind, Params, Speed};
use runtime::{Layers, Runtime, RuntimeConfig};

/// A slow crosswalk over x in [1, 2] on the 10 m grid, no other rule.
fn slow_zone() -> (Runtime, Params) {
    let crossing = rule("crosswalk", Kind::Region, None, None, Some(Speed::Slow));
    let p = program(
        Params::default(),
        vec![entry("crosswalk", Kind::Region, &[])],
        vec![crossing],
    );
    let frame = Frame {
        grid: GridSource::Fixed(grid_10m()),
        objects: vec![FrameObject {
            label: "crosswalk".into(),
            bbox: [1.0, -1.0, 2.0, 1.0],
            score: None,
        }],
        ..Frame::default()
    };
    let mut rt = Runtime::new(p, RuntimeConfig::default()).unwrap();
    rt.tick(&frame).unwrap();
    let params = rt.params().clone();
    (rt, params)
}

/// Cell centres along y = 0.025 from x = -3.975 to 3.975.
fn straight_path() -> Vec<Point2<f64>> {
    (20..180)
        .map(|ix| Point2::new(-5.0 + (ix as f64 + 0.5) * 0.05, 0.025))
        .collect()
}

fn profile(layers: &Layers, params: &Params, config: ProfileConfig) -> runtime::profile::SpeedProfile {
    let robot = runtime::program::RobotRule::default();
    speed_profile(layers, params, &robot, &grid_10m(), &straight_path(), config).unwrap()
}

#[test]
fn the_robot_is_slow_entering_a_slow_zone_and_speeds_up_after_it() {
    let (rt, params) = slow_zone();
    let layers = rt.layers().unwrap();
    let config = ProfileConfig::from_params(&params);
    let prof = profile(layers, &params, config);
    let slow = params.speed_slow_mps;
    let inside: Vec<_> = prof.points.iter().filter(|p| (1.0..=2.0).contains(&p.x)).collect();
    assert!(!inside.is_empty() && inside.iter().all(|p| p.speed_mps <= slow + 1e-12));
    // The last point before the zone is at the zone's speed already: its cell boundary is the zone's edge.
    let before = prof.points.iter().rfind(|p| p.x < 1.0).unwrap();
    assert!(before.speed_mps <= slow + 1e-12, "{before:?}");
    // Half a metre before the zone the speed is what 0.5 m/s^2 allows: sqrt(0.3^2 + 2 * 0.5 * d).
    let early = prof.points.iter().find(|p| (p.x - 0.475).abs() < 1e-9).unwrap();
    let d = 1.0 - 0.025 - 0.475 - 0.025;
    assert!(
        (early.speed_mps - (slow * slow + 2.0 * 0.5 * d).sqrt()).abs() < 0.02,
        "{early:?}"
    );
    // After the zone the robot speeds up as 0.5 m/s^2 allows, and it stops at the goal.
    let after = prof.points.iter().find(|p| (p.x - 2.525).abs() < 1e-9).unwrap();
    // The last slow point is the zone's last cell centre, x = 1.975, 0.55 m before.
    let accelerated = (slow * slow + 2.0 * 0.5 * 0.55).sqrt();
    assert!((after.speed_mps - accelerated).abs() < 0.02, "{after:?}");
    assert_eq!(prof.points.last().unwrap().speed_mps, 0.0);
    // No step between neighbours breaks the limits.
    for pair in prof.points.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let ds = b.s_m - a.s_m;
        assert!(b.speed_mps * b.speed_mps <= a.speed_mps * a.speed_mps + 2.0 * config.accel_mps2 * ds + 1e-9);
        assert!(a.speed_mps * a.speed_mps <= b.speed_mps * b.speed_mps + 2.0 * config.decel_mps2 * ds + 1e-9);
    }
    assert_eq!(prof.speed_at(1.0e9), Some(0.0));
}

#[test]
fn the_paper_mode_reads_the_robot_cell_only() {
    let (rt, params) = slow_zone();
    let config = ProfileConfig {
        lookahead: Lookahead::RobotCell,
        ..ProfileConfig::from_params(&params)
    };
    let prof = profile(rt.layers().unwrap(), &params, config);
    for p in &prof.points {
        assert_eq!(p.speed_mps, p.limit_mps);
        let expected = if (1.0..=2.0).contains(&p.x) {
            params.speed_slow_mps
        } else {
            params.max_speed_mps
        };
        assert_eq!(p.speed_mps, expected, "{p:?}");
    }
}

#[test]
fn a_kinematic_map_of_another_size_is_refused() {
    let (rt, params) = slow_zone();
    let robot = runtime::program::RobotRule::default();
    let other = GridSpec {
        width: 100,
        ..grid_10m()
    };
    let config = ProfileConfig::from_params(&params);
    let layers = rt.layers().unwrap();
    let e = speed_profile(layers, &params, &robot, &other, &straight_path(), config).unwrap_err();
    assert!(matches!(e, ProfileError::GridMismatch { .. }));
    assert!(e.to_string().contains("100 x 200"), "{e}");
    let mut broken = layers.clone();
    broken.vel_mask = Grid::filled(other, false);
    let e = speed_profile(&broken, &params, &robot, &grid_10m(), &straight_path(), config).unwrap_err();
    assert_eq!(e, ProfileError::MaskMismatch);
    let e = speed_profile(layers, &params, &robot, &grid_10m(), &[], config).unwrap_err();
    assert_eq!(e, ProfileError::EmptyPath);
    let nan = [Point2::new(0.0, 0.0), Point2::new(f64::NAN, 0.0)];
    let e = speed_profile(layers, &params, &robot, &grid_10m(), &nan, config).unwrap_err();
    assert_eq!(e, ProfileError::NonFinite { index: 1 });
    let bad = ProfileConfig {
        decel_mps2: 0.0,
        ..config
    };
    assert!(speed_profile(layers, &params, &robot, &grid_10m(), &straight_path(), bad).is_err());
}

#[test]
fn commands_are_clamped_to_the_platform_and_its_accelerations() {
    let p = Platform::SCOUT_2_0;
    let mut lim = CommandLimiter::new(p, DEFAULT_TIMEOUT_S).unwrap();
    lim.set_target(0.0, Twist { v: 9.0, w: -9.0 }, 0.0).unwrap();
    let mut out = Twist::STOP;
    for k in 0..=10 {
        out = lim.output(k as f64 * 0.02).unwrap();
    }
    // 0.2 s at 0.5 m/s^2 and 1 rad/s^2.
    assert!((out.v - 0.1).abs() < 1e-9 && (out.w + 0.2).abs() < 1e-9, "{out:?}");
    for k in 11..=400 {
        let t = k as f64 * 0.02;
        lim.set_target(t, Twist { v: 9.0, w: -9.0 }, t).unwrap();
        out = lim.output(t).unwrap();
    }
    assert_eq!(
        out,
        Twist {
            v: p.max_linear_mps,
            w: -p.max_angular_radps
        }
    );
    assert!(lim.output(1.0).is_err(), "time went backwards");
    assert!(lim.set_target(9.0, Twist { v: f64::NAN, w: 0.0 }, 9.0).is_err());
    assert!(CommandLimiter::new(p, 0.0).is_err());
    assert!(CommandLimiter::new(p.with_decel(f64::NAN), 0.5).is_err());
}

#[test]
fn missing_ticks_or_a_stale_costmap_ramp_the_robot_to_a_stop_after_the_timeout() {
    for stale_costmap in [false, true] {
        let mut lim = CommandLimiter::new(Platform::SCOUT_2_0, DEFAULT_TIMEOUT_S).unwrap();
        // Cruising at 1 m/s, ticks at 10 Hz, until t = 4 s.
        let mut out = Twist::STOP;
        for k in 0..200 {
            let t = k as f64 * 0.02;
            if k % 5 == 0 {
                lim.set_target(t, Twist { v: 1.0, w: 0.0 }, t).unwrap();
            }
            out = lim.output(t).unwrap();
        }
        assert!((out.v - 1.0).abs() < 1e-9);
        let last_tick = 195.0 * 0.02;
        // Then either no tick arrives, or ticks arrive computed from the costmap of `last_tick`.
        let mut trace = Vec::new();
        for k in 200..500 {
            let t = k as f64 * 0.02;
            if stale_costmap && k % 5 == 0 {
                lim.set_target(t, Twist { v: 1.0, w: 0.0 }, last_tick).unwrap();
            }
            trace.push((t, lim.output(t).unwrap().v));
        }
        for &(t, v) in &trace {
            let since = t - (last_tick + DEFAULT_TIMEOUT_S);
            if since < -1e-9 {
                assert_eq!(v, 1.0, "holds until the timeout (t = {t})");
            } else {
                // Down at the deceleration limit, one 20 ms step behind at most.
                let expected = (1.0 - 0.5 * since).max(0.0);
                assert!((v - expected).abs() <= 0.5 * 0.02 + 1e-9, "t = {t}: {v} vs {expected}");
            }
        }
        assert_eq!(trace.last().unwrap().1, 0.0, "stopped");
    }
}

#[test]
fn a_real_speed_limit_is_never_sent_as_zero() {
    for mps in [0.0, 1e-12, -0.5, 0.3] {
        let m = SpeedLimitMsg::absolute(mps).unwrap();
        assert!(
            !m.is_no_limit() && m.speed_limit >= MIN_SENT_LIMIT && !m.percentage,
            "{mps}: {m:?}"
        );
        let m = SpeedLimitMsg::percent_of(mps, 1.5).unwrap();
        assert!(
            !m.is_no_limit() && m.speed_limit >= MIN_SENT_LIMIT && m.percentage,
            "{mps}: {m:?}"
        );
    }
    assert_eq!(SpeedLimitMsg::absolute(0.3).unwrap().speed_limit, 0.3);
    assert_eq!(SpeedLimitMsg::percent_of(0.3, 1.5).unwrap().speed_limit, 20.0);
    assert!(SpeedLimitMsg::NO_LIMIT.is_no_limit());
    assert!(SpeedLimitMsg::absolute(f64::NAN).is_err());
    assert!(SpeedLimitMsg::percent_of(0.3, 0.0).is_err());
}
