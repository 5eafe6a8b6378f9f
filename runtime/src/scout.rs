//! The AgileX SCOUT 2.0's CAN interface (AgileX protocol v2, 500 kbit/s), as far as
//! driving it needs:
//!
//! | frame | ID | DLC | bytes |
//! |---|---|---|---|
//! | control mode | `0x421` | 1 | byte 0 = `0x01`: commands come from CAN |
//! | motion command | `0x111` | 8 | 0-1 linear speed, mm/s; 2-3 angular speed, 0.001 rad/s; both int16 big-endian; 4-7 zero |
//!
//! The motion command must be repeated at 50 Hz or more, or the base stops. Frames are
//! written as candump log lines, `(seconds.microseconds) can0 111#05DC000000000000`, which
//! can-utils' `canplayer -I FILE` replays onto a bus. With the non-default `socketcan`
//! feature, [`socket::ScoutBus`] sends them on a real SocketCAN interface, brought up with
//! `ip link set can0 up type can bitrate 500000`.

use crate::command::Twist;
use std::fmt;
use std::io::Write;

/// ID of the control-mode frame.
pub const CONTROL_MODE_ID: u16 = 0x421;
/// Byte 0 of the control-mode frame for CAN command mode.
pub const CAN_COMMAND_MODE: u8 = 0x01;
/// ID of the motion-command frame.
pub const MOTION_COMMAND_ID: u16 = 0x111;
/// The bus bit rate, bit/s.
pub const BITRATE: u32 = 500_000;
/// The lowest rate at which motion commands keep the base moving, Hz.
pub const MIN_COMMAND_HZ: f64 = 50.0;

/// A classic CAN frame with an 11-bit ID.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CanFrame {
    /// The 11-bit identifier.
    pub id: u16,
    /// Data length, 0..=8.
    pub dlc: u8,
    /// The data bytes; those past `dlc` are zero.
    pub data: [u8; 8],
}

impl CanFrame {
    /// Returns the frame's data bytes.
    pub fn payload(&self) -> &[u8] {
        let n = usize::from(self.dlc.min(8));
        &self.data[..n]
    }
}

/// Returns the control-mode frame that puts the base in CAN command mode.
pub fn control_mode_frame() -> CanFrame {
    CanFrame {
        id: CONTROL_MODE_ID,
        dlc: 1,
        data: [CAN_COMMAND_MODE, 0, 0, 0, 0, 0, 0, 0],
    }
}

/// Returns the motion-command frame of a command: speeds rounded to mm/s and 0.001 rad/s
/// and saturated to int16 (a NaN speed is sent as 0).
pub fn motion_frame(command: Twist) -> CanFrame {
    let [v0, v1] = to_i16(command.v * 1000.0).to_be_bytes();
    let [w0, w1] = to_i16(command.w * 1000.0).to_be_bytes();
    CanFrame {
        id: MOTION_COMMAND_ID,
        dlc: 8,
        data: [v0, v1, w0, w1, 0, 0, 0, 0],
    }
}

/// Rounds and saturates to int16; NaN becomes 0 (a float-to-int `as` cast saturates).
fn to_i16(v: f64) -> i16 {
    v.round() as i16
}

/// Writes frames as candump log lines (`candump -L` format).
#[derive(Debug)]
pub struct CandumpLog<W: Write> {
    out: W,
    interface: String,
}

/// Why a log line could not be written.
#[derive(Debug)]
pub enum LogError {
    /// The timestamp is negative or not finite.
    BadTime(f64),
    /// The interface name is empty or holds white space.
    BadInterface(String),
    /// Writing failed.
    Io(std::io::Error),
}

impl fmt::Display for LogError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::BadTime(t) => write!(
                f,
                "a candump timestamp must be a finite number of at least 0, found {t}"
            ),
            Self::BadInterface(name) => write!(f, "`{name}` is not a CAN interface name"),
            Self::Io(e) => write!(f, "cannot write the CAN log: {e}"),
        }
    }
}

impl std::error::Error for LogError {}

impl<W: Write> CandumpLog<W> {
    /// Creates a log for an interface such as `can0`.
    pub fn new(out: W, interface: &str) -> Result<Self, LogError> {
        if interface.is_empty() || interface.chars().any(char::is_whitespace) {
            return Err(LogError::BadInterface(interface.to_string()));
        }
        Ok(Self {
            out,
            interface: interface.to_string(),
        })
    }

    /// Writes one frame received at `time_s` seconds.
    pub fn write(&mut self, time_s: f64, frame: &CanFrame) -> Result<(), LogError> {
        let line = log_line(time_s, &self.interface, frame)?;
        writeln!(self.out, "{line}").map_err(LogError::Io)
    }

    /// Flushes and returns the writer.
    pub fn finish(mut self) -> Result<W, LogError> {
        self.out.flush().map_err(LogError::Io)?;
        Ok(self.out)
    }
}

/// Returns one candump log line: `(0000000012.345678) can0 111#05DC000000000000`.
pub fn log_line(time_s: f64, interface: &str, frame: &CanFrame) -> Result<String, LogError> {
    if !(time_s.is_finite() && time_s >= 0.0) {
        return Err(LogError::BadTime(time_s));
    }
    let micros = (time_s * 1e6).round() as u64;
    let data: String = frame.payload().iter().map(|b| format!("{b:02X}")).collect();
    Ok(format!(
        "({:010}.{:06}) {interface} {:03X}#{data}",
        micros / 1_000_000,
        micros % 1_000_000,
        frame.id
    ))
}

/// Sending frames on a real SocketCAN interface (feature `socketcan`).
#[cfg(feature = "socketcan")]
pub mod socket {
    use super::CanFrame;
    use socketcan::{CanSocket, EmbeddedFrame, Socket, StandardId};

    /// A SocketCAN interface brought up at 500 kbit/s
    /// (`ip link set can0 up type can bitrate 500000`).
    pub struct ScoutBus {
        socket: CanSocket,
    }

    impl ScoutBus {
        /// Opens an interface such as `can0`.
        pub fn open(interface: &str) -> std::io::Result<Self> {
            Ok(Self {
                socket: CanSocket::open(interface)?,
            })
        }

        /// Sends one frame.
        pub fn send(&self, frame: &CanFrame) -> std::io::Result<()> {
            let invalid = |what: &str| std::io::Error::new(std::io::ErrorKind::InvalidInput, what.to_string());
            let id = StandardId::new(frame.id).ok_or_else(|| invalid("not an 11-bit CAN ID"))?;
            let out = socketcan::CanFrame::new(id, frame.payload()).ok_or_else(|| invalid("more than 8 data bytes"))?;
            self.socket.write_frame(&out)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::command::Platform;

    #[test]
    fn frames_follow_the_protocol_table() {
        assert_eq!(control_mode_frame().payload(), [0x01]);
        let f = motion_frame(Twist {
            v: 1.5,
            w: -Platform::SCOUT_2_0.max_angular_radps,
        });
        assert_eq!((f.id, f.dlc), (0x111, 8));
        // 1500 = 0x05DC; -523.5 rounds away from zero to -524 = 0xFDF4.
        assert_eq!(f.data, [0x05, 0xDC, 0xFD, 0xF4, 0, 0, 0, 0]);
        assert_eq!(
            motion_frame(Twist { v: f64::NAN, w: 1e9 }).data[..4],
            [0, 0, 0x7F, 0xFF]
        );
    }

    #[test]
    fn log_lines_are_candump_lines() {
        let line = log_line(12.3456789, "can0", &control_mode_frame()).unwrap();
        assert_eq!(line, "(0000000012.345679) can0 421#01");
        assert!(log_line(-1.0, "can0", &control_mode_frame()).is_err());
        assert!(CandumpLog::new(Vec::new(), "can 0").is_err());
    }
}
