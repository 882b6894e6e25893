//! ζ ↔ Odometry: quaternion ↔ ZYX Euler at random angles, yaw unwrapping over several turns,
//! the rotation the quaternion stands for, and what is refused.

use core::f64::consts::PI;
use rosmsg::*;

struct Lcg(u64);
impl Lcg {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// R = Rz(ψ) Ry(θ) Rx(φ), written out independently of the code under test.
fn zyx_rotation([r, p, y]: [f64; 3]) -> [[f64; 3]; 3] {
    let (sr, cr) = r.sin_cos();
    let (sp, cp) = p.sin_cos();
    let (sy, cy) = y.sin_cos();
    [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
}

fn quaternion_rotation(q: &Quaternion) -> [[f64; 3]; 3] {
    let (w, x, y, z) = (q.w, q.x, q.y, q.z);
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

#[test]
fn euler_quaternion_euler_at_random_angles() {
    let mut rng = Lcg(7);
    for _ in 0..10_000 {
        let rpy = [
            rng.uniform(-PI, PI),
            rng.uniform(-0.49 * PI, 0.49 * PI),
            rng.uniform(-PI, PI),
        ];
        let q = quaternion_from_euler(rpy);
        let norm = (q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z).sqrt();
        assert!((norm - 1.0).abs() < 1e-15);
        let back = euler_from_quaternion(&q);
        for i in 0..3 {
            assert!((back[i] - rpy[i]).abs() < 1e-9, "{rpy:?} -> {back:?}");
        }
        let (a, b) = (zyx_rotation(rpy), quaternion_rotation(&q));
        for i in 0..3 {
            for j in 0..3 {
                assert!((a[i][j] - b[i][j]).abs() < 1e-14);
            }
        }
    }
}

#[test]
fn known_quaternions() {
    // 90° yaw: the body x axis points along world +y (ENU north).
    let q = quaternion_from_euler([0.0, 0.0, PI / 2.0]);
    let h = 0.5f64.sqrt();
    assert!((q.w - h).abs() < 1e-15 && (q.z - h).abs() < 1e-15 && q.x == 0.0 && q.y == 0.0);
    // The quaternion and its negative are the same rotation.
    let neg = Quaternion {
        x: -q.x,
        y: -q.y,
        z: -q.z,
        w: -q.w,
    };
    assert!((euler_from_quaternion(&neg)[2] - PI / 2.0).abs() < 1e-15);
}

#[test]
fn yaw_is_unwrapped_over_several_turns() {
    // The vehicle spins three and a half turns one way and back; each message's yaw comes
    // back continuous from the wrapped quaternion.
    let mut previous: Option<f64> = None;
    let steps = 2000;
    for k in 0..=2 * steps {
        let k = if k <= steps { k } else { 2 * steps - k };
        let yaw = -1.0 + 7.0 * PI * k as f64 / steps as f64;
        let state = [0.0, 0.0, -2.0, 0.0, 0.0, yaw, 0.0, 0.0, 0.0, 0.0, 0.0, 0.3];
        let odom = odometry_from_state(Time::default(), "world", "base_link", &state);
        let read = state_from_odometry(&odom, previous, 1e-3).unwrap();
        if previous.is_some() {
            assert!(
                (read.state[5] - yaw).abs() < 1e-9,
                "k {k}: {} vs {yaw}",
                read.state[5]
            );
        }
        previous = Some(read.state[5]);
    }
    assert!((unwrap_near(0.1, 4.0 * PI) - (4.0 * PI + 0.1)).abs() < 1e-12);
    assert!((unwrap_near(-3.1, 3.1) - (2.0 * PI - 3.1)).abs() < 1e-12);
}

#[test]
fn state_round_trips_through_odometry() {
    let mut rng = Lcg(11);
    for _ in 0..1000 {
        let mut s = [0.0; 12];
        for v in s.iter_mut() {
            *v = rng.uniform(-3.0, 3.0);
        }
        s[4] = rng.uniform(-1.5, 1.5);
        let odom = odometry_from_state(Time::default(), "world", "base_link", &s);
        assert_eq!(odom.twist.twist.linear.to_array(), [s[6], s[7], s[8]]);
        assert_eq!(odom.twist.twist.angular.to_array(), [s[9], s[10], s[11]]);
        let back = state_from_odometry(&odom, Some(s[5]), 1e-3).unwrap().state;
        for i in 0..12 {
            assert!((back[i] - s[i]).abs() < 1e-9, "{i}: {s:?} {back:?}");
        }
    }
}

fn level_odometry() -> Odometry {
    odometry_from_state(Time::default(), "world", "rexrov2/base_link", &[0.0; 12])
}

#[test]
fn non_finite_fields_are_named() {
    let mut m = level_odometry();
    m.pose.pose.position.y = f64::NAN;
    assert_eq!(
        state_from_odometry(&m, None, 1e-3),
        Err(StateError::NonFinite {
            field: "pose.pose.position.y"
        })
    );
    let mut m = level_odometry();
    m.twist.twist.angular.z = f64::INFINITY;
    assert_eq!(
        state_from_odometry(&m, None, 1e-3),
        Err(StateError::NonFinite {
            field: "twist.twist.angular.z"
        })
    );
}

#[test]
fn quaternion_norm_is_normalised_or_refused() {
    let mut m = level_odometry();
    m.pose.pose.orientation = Quaternion {
        x: 0.0,
        y: 0.0,
        z: 0.6,
        w: 0.8 * 1.0005,
    };
    let read = state_from_odometry(&m, None, 1e-3).unwrap();
    assert!(read.quaternion_norm_error > 3e-4 && read.quaternion_norm_error < 5e-4);
    let expected_yaw = euler_from_quaternion(&Quaternion {
        x: 0.0,
        y: 0.0,
        z: 0.6,
        w: 0.8,
    })[2];
    assert!((read.state[5] - expected_yaw).abs() < 1e-3);
    m.pose.pose.orientation = Quaternion {
        x: 0.0,
        y: 0.0,
        z: 0.0,
        w: 0.9,
    };
    assert!(matches!(
        state_from_odometry(&m, None, 1e-3),
        Err(StateError::QuaternionNorm { .. })
    ));
    m.pose.pose.orientation = Quaternion {
        x: 0.0,
        y: 0.0,
        z: 0.0,
        w: 0.0,
    };
    assert!(state_from_odometry(&m, None, 1e-3).is_err());
}

#[test]
fn ned_frames_are_refused() {
    let mut m = level_odometry();
    m.header.frame_id = "world_ned".into();
    assert!(matches!(
        state_from_odometry(&m, None, 1e-3),
        Err(StateError::NedFrame { .. })
    ));
    let mut m = level_odometry();
    m.child_frame_id = "rexrov2/base_link_ned".into();
    assert!(matches!(
        state_from_odometry(&m, None, 1e-3),
        Err(StateError::NedFrame { .. })
    ));
}
