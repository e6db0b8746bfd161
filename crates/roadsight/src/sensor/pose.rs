//! Sensor poses: position in metres, orientation in degrees.

use serde::{Deserialize, Serialize};

/// A sensor pose in the world frame: position in metres, orientation as roll, pitch and yaw in
/// degrees, with `world_from_sensor` rotation `R = Rz(yaw) Ry(pitch) Rx(roll)`.
///
/// # Units
/// Metres and degrees. A positive pitch turns the sensor's forward axis (x) down.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Pose {
    /// Position x, metres.
    pub x: f64,
    /// Position y, metres.
    pub y: f64,
    /// Position z, metres.
    pub z: f64,
    /// Rotation about the sensor's x axis, degrees.
    #[serde(default)]
    pub roll_deg: f64,
    /// Rotation about the sensor's y axis, degrees.
    #[serde(default)]
    pub pitch_deg: f64,
    /// Rotation about the world z axis, degrees.
    #[serde(default)]
    pub yaw_deg: f64,
}

impl Pose {
    /// A pose at `(x, y, z)` looking along +x, untilted.
    pub fn at(x: f64, y: f64, z: f64) -> Pose {
        Pose {
            x,
            y,
            z,
            ..Pose::default()
        }
    }

    /// The position in world metres.
    pub fn position(&self) -> [f64; 3] {
        [self.x, self.y, self.z]
    }

    /// The components in search order: x, y, z, roll, pitch, yaw.
    pub fn components(&self) -> [f64; 6] {
        [
            self.x,
            self.y,
            self.z,
            self.roll_deg,
            self.pitch_deg,
            self.yaw_deg,
        ]
    }

    /// The pose of [`Pose::components`].
    pub fn from_components(v: [f64; 6]) -> Pose {
        Pose {
            x: v[0],
            y: v[1],
            z: v[2],
            roll_deg: v[3],
            pitch_deg: v[4],
            yaw_deg: v[5],
        }
    }

    /// Whether every component is finite.
    pub fn is_finite(&self) -> bool {
        self.components().iter().all(|v| v.is_finite())
    }

    /// The `world_from_sensor` rotation matrix `Rz(yaw) Ry(pitch) Rx(roll)`, row-major.
    pub fn world_from_sensor(&self) -> [[f64; 3]; 3] {
        let (sr, cr) = self.roll_deg.to_radians().sin_cos();
        let (sp, cp) = self.pitch_deg.to_radians().sin_cos();
        let (sy, cy) = self.yaw_deg.to_radians().sin_cos();
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    }
}

/// `m * v` for a row-major 3 x 3 matrix.
pub(crate) fn rotate(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [
        m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
        m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
        m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: [f64; 3], b: [f64; 3]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12)
    }

    #[test]
    fn yaw_turns_forward_to_left() {
        let p = Pose {
            yaw_deg: 90.0,
            ..Pose::default()
        };
        assert!(close(
            rotate(&p.world_from_sensor(), [1.0, 0.0, 0.0]),
            [0.0, 1.0, 0.0]
        ));
    }

    #[test]
    fn positive_pitch_looks_down() {
        let p = Pose {
            pitch_deg: 90.0,
            ..Pose::default()
        };
        assert!(close(
            rotate(&p.world_from_sensor(), [1.0, 0.0, 0.0]),
            [0.0, 0.0, -1.0]
        ));
    }

    #[test]
    fn roll_turns_left_to_up() {
        let p = Pose {
            roll_deg: 90.0,
            ..Pose::default()
        };
        assert!(close(
            rotate(&p.world_from_sensor(), [0.0, 1.0, 0.0]),
            [0.0, 0.0, 1.0]
        ));
    }

    #[test]
    fn order_is_yaw_after_pitch_after_roll() {
        let p = Pose {
            roll_deg: 10.0,
            pitch_deg: 20.0,
            yaw_deg: 30.0,
            ..Pose::default()
        };
        let only = |r: f64, pi: f64, y: f64| Pose {
            roll_deg: r,
            pitch_deg: pi,
            yaw_deg: y,
            ..Pose::default()
        };
        let v = [0.3, -0.5, 0.8];
        let composed = rotate(
            &only(0.0, 0.0, 30.0).world_from_sensor(),
            rotate(
                &only(0.0, 20.0, 0.0).world_from_sensor(),
                rotate(&only(10.0, 0.0, 0.0).world_from_sensor(), v),
            ),
        );
        assert!(close(rotate(&p.world_from_sensor(), v), composed));
    }
}
