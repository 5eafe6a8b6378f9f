//! Velocity commands for the platform: clamping, acceleration limits, the stale-input
//! stop, and Nav2's `SpeedLimit` message.
//!
//! [`CommandLimiter`] sits between a tracker and the motor controller. Every target
//! `(v, w)` is clamped to the platform ([`Platform::SCOUT_2_0`]: 1.5 m/s, 0.5235 rad/s),
//! and the output moves towards it no faster than the acceleration limits allow. If no
//! target arrives for `timeout` seconds (missing ticks), or the costmap the target was
//! computed from is older than `timeout` (a stale costmap), the target becomes a stop and
//! the output ramps down to it at the deceleration limit. The default timeout is 0.5 s.

use serde::Serialize;
use std::fmt;

/// The limits of a differential-drive platform.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Platform {
    /// Largest translational speed, m/s.
    pub max_linear_mps: f64,
    /// Largest rotational speed, rad/s.
    pub max_angular_radps: f64,
    /// Largest translational acceleration, m/s^2.
    pub accel_mps2: f64,
    /// Largest translational deceleration, m/s^2.
    pub decel_mps2: f64,
    /// Largest rotational acceleration, rad/s^2.
    pub angular_accel_radps2: f64,
}

impl Platform {
    /// The AgileX SCOUT 2.0: 1.5 m/s and 0.5235 rad/s (the specification's figure, just
    /// under 30 degrees per second); 0.5 m/s^2 both ways and 1 rad/s^2 are this project's
    /// conservative defaults.
    // The specification states 0.5235 rad/s, not pi / 6.
    #[allow(clippy::approx_constant)]
    pub const SCOUT_2_0: Platform = Platform {
        max_linear_mps: 1.5,
        max_angular_radps: 0.5235,
        accel_mps2: 0.5,
        decel_mps2: 0.5,
        angular_accel_radps2: 1.0,
    };

    /// Returns the platform with another deceleration limit (the `decel` parameter).
    pub fn with_decel(self, decel_mps2: f64) -> Platform {
        Platform { decel_mps2, ..self }
    }

    /// Checks that every limit is a finite positive number.
    pub fn check(&self) -> Result<(), CommandError> {
        let limits = [
            ("max_linear_mps", self.max_linear_mps),
            ("max_angular_radps", self.max_angular_radps),
            ("accel_mps2", self.accel_mps2),
            ("decel_mps2", self.decel_mps2),
            ("angular_accel_radps2", self.angular_accel_radps2),
        ];
        match limits.iter().find(|(_, v)| !(v.is_finite() && *v > 0.0)) {
            Some((name, v)) => Err(CommandError::BadLimit { name, value: *v }),
            None => Ok(()),
        }
    }

    /// Returns a command clamped to the platform's speeds.
    pub fn clamp(&self, t: Twist) -> Twist {
        Twist {
            v: t.v.clamp(-self.max_linear_mps, self.max_linear_mps),
            w: t.w.clamp(-self.max_angular_radps, self.max_angular_radps),
        }
    }
}

/// A rectangular robot footprint centred on the base frame's origin, its length along
/// the robot's heading.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Footprint {
    /// Along the heading, m.
    pub length_m: f64,
    /// Across the heading, m.
    pub width_m: f64,
}

impl Footprint {
    /// The AgileX SCOUT 2.0's outline: 0.93 m x 0.70 m (its inscribed radius, 0.35 m, is
    /// the `robot_radius` parameter's default).
    pub const SCOUT_2_0: Footprint = Footprint {
        length_m: 0.93,
        width_m: 0.70,
    };
}

/// A velocity command: translational `v` (m/s, forward positive) and rotational `w`
/// (rad/s, counter-clockwise positive).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Twist {
    /// m/s.
    pub v: f64,
    /// rad/s.
    pub w: f64,
}

impl Twist {
    /// Standing still.
    pub const STOP: Twist = Twist { v: 0.0, w: 0.0 };
}

/// Why a command was refused.
#[derive(Debug, Clone, PartialEq)]
pub enum CommandError {
    /// A speed or a time is NaN or infinite.
    NonFinite(&'static str),
    /// Time went backwards.
    TimeReversed {
        /// The last time seen, s.
        last: f64,
        /// The time given, s.
        now: f64,
    },
    /// A platform limit or the timeout is not a finite positive number.
    BadLimit {
        /// Its name.
        name: &'static str,
        /// Its value.
        value: f64,
    },
}

impl fmt::Display for CommandError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFinite(what) => write!(f, "{what} is not a finite number"),
            Self::TimeReversed { last, now } => write!(f, "time went backwards from {last} s to {now} s"),
            Self::BadLimit { name, value } => write!(f, "`{name}` must be a finite positive number, found {value}"),
        }
    }
}

impl std::error::Error for CommandError {}

/// The default stale-input timeout, s.
pub const DEFAULT_TIMEOUT_S: f64 = 0.5;

/// Clamps, rate-limits and times out velocity commands.
#[derive(Debug, Clone, PartialEq)]
pub struct CommandLimiter {
    platform: Platform,
    timeout_s: f64,
    target: Twist,
    target_at: Option<f64>,
    costmap_at: Option<f64>,
    output: Twist,
    output_at: Option<f64>,
}

impl CommandLimiter {
    /// Creates a limiter standing still, with no target yet.
    pub fn new(platform: Platform, timeout_s: f64) -> Result<Self, CommandError> {
        platform.check()?;
        if !(timeout_s.is_finite() && timeout_s > 0.0) {
            return Err(CommandError::BadLimit {
                name: "timeout_s",
                value: timeout_s,
            });
        }
        Ok(Self {
            platform,
            timeout_s,
            target: Twist::STOP,
            target_at: None,
            costmap_at: None,
            output: Twist::STOP,
            output_at: None,
        })
    }

    /// Returns the platform.
    pub fn platform(&self) -> &Platform {
        &self.platform
    }

    /// Sets the target computed at time `now` from a costmap stamped `costmap_at` (s).
    pub fn set_target(&mut self, now: f64, target: Twist, costmap_at: f64) -> Result<(), CommandError> {
        finite(now, "the time")?;
        finite(costmap_at, "the costmap's time")?;
        finite(target.v, "the target's linear speed")?;
        finite(target.w, "the target's angular speed")?;
        self.target = self.platform.clamp(target);
        self.target_at = Some(now);
        self.costmap_at = Some(costmap_at);
        Ok(())
    }

    /// Returns whether the input is stale at `now`: no target for longer than the timeout,
    /// or its costmap older than the timeout (never a target at all counts as stale).
    pub fn stale(&self, now: f64) -> bool {
        let old = |at: Option<f64>| at.is_none_or(|t| now - t > self.timeout_s);
        old(self.target_at) || old(self.costmap_at)
    }

    /// Returns the command to send at `now` (call it at the bus rate, 50 Hz or more).
    pub fn output(&mut self, now: f64) -> Result<Twist, CommandError> {
        finite(now, "the time")?;
        let dt = match self.output_at {
            Some(last) if now < last => return Err(CommandError::TimeReversed { last, now }),
            Some(last) => now - last,
            None => 0.0,
        };
        let goal = if self.stale(now) { Twist::STOP } else { self.target };
        let p = &self.platform;
        let v = ramp(self.output.v, goal.v, p.accel_mps2 * dt, p.decel_mps2 * dt);
        let step_w = p.angular_accel_radps2 * dt;
        let w = ramp(self.output.w, goal.w, step_w, step_w);
        self.output = p.clamp(Twist { v, w });
        self.output_at = Some(now);
        Ok(self.output)
    }
}

/// Moves `from` towards `to` by at most `up` when speeding up and `down` when slowing down.
fn ramp(from: f64, to: f64, up: f64, down: f64) -> f64 {
    let slowing = to.abs() < from.abs() || to.signum() != from.signum();
    let step = if slowing { down } else { up };
    from + (to - from).clamp(-step, step)
}

fn finite(v: f64, what: &'static str) -> Result<(), CommandError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(CommandError::NonFinite(what))
    }
}

/// The smallest speed limit sent to Nav2, m/s (or percent). Nav2 reads a `speed_limit` of
/// 0 as "no limit", so a real limit at or near zero is sent as this instead.
pub const MIN_SENT_LIMIT: f64 = 0.001;

/// The equivalent of `nav2_msgs/msg/SpeedLimit`, without its header.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpeedLimitMsg {
    /// Whether `speed_limit` is a percentage of the controller's maximum speed.
    pub percentage: bool,
    /// The limit, m/s or percent; exactly 0 only for "no limit".
    pub speed_limit: f64,
}

impl SpeedLimitMsg {
    /// "No limit": the controller's own maximum speed applies.
    pub const NO_LIMIT: SpeedLimitMsg = SpeedLimitMsg {
        percentage: false,
        speed_limit: 0.0,
    };

    /// Returns the message of an absolute limit in m/s; a limit at or below
    /// [`MIN_SENT_LIMIT`] (including 0) is sent as that minimum, never as "no limit".
    pub fn absolute(mps: f64) -> Result<Self, CommandError> {
        finite(mps, "the speed limit")?;
        Ok(Self {
            percentage: false,
            speed_limit: mps.max(MIN_SENT_LIMIT),
        })
    }

    /// Returns the message of a limit as a percentage of `max_mps` (at most 100, at least
    /// [`MIN_SENT_LIMIT`] percent).
    pub fn percent_of(mps: f64, max_mps: f64) -> Result<Self, CommandError> {
        finite(mps, "the speed limit")?;
        if !(max_mps.is_finite() && max_mps > 0.0) {
            return Err(CommandError::BadLimit {
                name: "max_speed",
                value: max_mps,
            });
        }
        Ok(Self {
            percentage: true,
            speed_limit: (100.0 * mps / max_mps).clamp(MIN_SENT_LIMIT, 100.0),
        })
    }

    /// Returns whether the message means "no limit".
    pub fn is_no_limit(&self) -> bool {
        self.speed_limit == 0.0
    }
}
