//! A waypoint set made into a time-parametrised reference (UUV Simulator's
//! `WPTrajectoryGenerator` with the LIPB interpolator, plus an arc-length time law).

use crate::arc_length::ArcLength;
use crate::clock::Clock;
use crate::error::TrajectoryError;
use crate::heading::Heading;
use crate::options::TrajectoryOptions;
use crate::path::{Path, PathPoint};
use crate::reference::Reference;
use crate::vec3::{scale, sub, Vec3};
use crate::waypoint::WaypointSet;

/// The finite-difference time step of velocities, yaw and accelerations, s
/// (`wp_trajectory_generator._t_step`).
pub const TIME_STEP_S: f64 = 0.001;

/// A reference trajectory: evaluate it at any time with [`Trajectory::reference`].
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    waypoints: WaypointSet,
    options: TrajectoryOptions,
    path: Path,
    arc: ArcLength,
    clock: Clock,
    heading: Heading,
}

impl Trajectory {
    /// Build the LIPB path through `waypoints` (converted to `world`) and time it.
    pub fn new(
        waypoints: &WaypointSet,
        options: &TrajectoryOptions,
    ) -> Result<Trajectory, TrajectoryError> {
        options.validate()?;
        let waypoints = waypoints.to_world();
        let path = Path::lipb(&waypoints.points(), options.radius)?;
        let arc = ArcLength::new(&path);
        let speeds: Vec<f64> = waypoints
            .waypoints()
            .iter()
            .map(|w| w.max_forward_speed)
            .collect();
        let clock = Clock::new(options, &path, &arc, &speeds);
        let heading = Heading::new(&path, &waypoints);
        Ok(Trajectory {
            waypoints,
            options: *options,
            path,
            arc,
            clock,
            heading,
        })
    }

    /// The waypoints, in `world`.
    pub fn waypoints(&self) -> &WaypointSet {
        &self.waypoints
    }

    /// The options it was built with.
    pub fn options(&self) -> &TrajectoryOptions {
        &self.options
    }

    /// The geometric path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// True arc length of the path, m.
    pub fn length(&self) -> f64 {
        self.arc.total()
    }

    /// t0, s.
    pub fn start_time(&self) -> f64 {
        self.clock.start()
    }

    /// T, s.
    pub fn duration(&self) -> f64 {
        self.clock.duration()
    }

    /// t0 + T, s.
    pub fn end_time(&self) -> f64 {
        self.clock.start() + self.clock.duration()
    }

    /// Where on the path the reference is at t (clamped to the ends), and the path fraction.
    pub fn path_point(&self, t: f64) -> (PathPoint, f64) {
        self.clock.locate(&self.path, &self.arc, t)
    }

    /// Reference position at t, m (the first point before t0, the last after the end).
    pub fn position(&self, t: f64) -> Vec3 {
        self.path.point(self.path_point(t).0)
    }

    /// Unwrapped yaw at t: the yaw of the displacement over the last time step, plus the
    /// heading offset.
    pub fn yaw(&self, t: f64) -> f64 {
        let t = t.clamp(self.start_time(), self.end_time());
        let (at, _) = self.path_point(t);
        let step = sub(self.path.point(at), self.position(t - TIME_STEP_S));
        self.heading.tangent_yaw(at, step) + self.heading.offset(self.path.parameter(at))
    }

    /// World velocity by the backward difference over one time step; zero before t0 + Δt
    /// and after the end (`wp_trajectory_generator._generate_vel`).
    pub fn world_velocity(&self, t: f64) -> Vec3 {
        if t - TIME_STEP_S < self.start_time() || t > self.end_time() {
            return [0.0; 3];
        }
        scale(
            1.0 / TIME_STEP_S,
            sub(self.position(t), self.position(t - TIME_STEP_S)),
        )
    }

    fn yaw_rate(&self, t: f64) -> f64 {
        if t - TIME_STEP_S < self.start_time() || t > self.end_time() {
            return 0.0;
        }
        (self.yaw(t) - self.yaw(t - TIME_STEP_S)) / TIME_STEP_S
    }

    /// The full reference at t: pose, body twist, world velocity, acceleration, path fraction.
    /// Before t0 it is the first point at rest; after the end, the last point at rest. The
    /// acceleration is the backward difference of the velocity, so where the velocity jumps
    /// (LIPB starts and stops at full speed, as UUV Simulator does) it spikes for one step.
    pub fn reference(&self, t: f64) -> Reference {
        let velocity = self.world_velocity(t);
        let acceleration = scale(
            1.0 / TIME_STEP_S,
            sub(velocity, self.world_velocity(t - TIME_STEP_S)),
        );
        Reference::from_motion(
            t,
            self.position(t),
            self.yaw(t),
            velocity,
            self.yaw_rate(t),
            acceleration,
            self.path_point(t).1,
        )
    }

    /// References from t0 to the end every `dt` seconds (the end included).
    pub fn sample(&self, dt: f64) -> Vec<Reference> {
        if !(dt.is_finite() && dt > 0.0) {
            return Vec::new();
        }
        let steps = (self.duration() / dt).floor() as usize;
        let mut out: Vec<Reference> = (0..=steps)
            .map(|i| self.reference(self.start_time() + i as f64 * dt))
            .collect();
        if self.start_time() + steps as f64 * dt < self.end_time() {
            out.push(self.reference(self.end_time()));
        }
        out
    }
}
