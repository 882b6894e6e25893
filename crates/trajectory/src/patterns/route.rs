//! Chain patterns into one waypoint list.

use crate::error::WaypointError;
use crate::vec3::{distance, Vec3};
use crate::waypoint::WaypointSet;

/// Points joined end to end; a pattern that starts where the route ends continues it, any
/// other is reached by a straight line.
#[derive(Debug, Clone, PartialEq)]
pub struct Route {
    points: Vec<Vec3>,
}

/// Two points closer than this are the same point, m.
const SAME_POINT_M: f64 = 1e-6;

impl Route {
    /// A route that starts at `start`.
    pub fn start(start: Vec3) -> Route {
        Route {
            points: vec![start],
        }
    }

    /// Append `points`, dropping the first if it is where the route already ends.
    pub fn then(&mut self, points: Vec<Vec3>) -> &mut Route {
        let joins = match (self.points.last(), points.first()) {
            (Some(&end), Some(&first)) => distance(end, first) < SAME_POINT_M,
            _ => false,
        };
        self.points
            .extend(points.into_iter().skip(usize::from(joins)));
        self
    }

    /// The last point.
    pub fn end(&self) -> Vec3 {
        self.points[self.points.len() - 1]
    }

    /// The points so far.
    pub fn points(&self) -> &[Vec3] {
        &self.points
    }

    /// The route as a waypoint set at `max_forward_speed`, each coordinate rounded to
    /// `decimals` places so that the file holds short numbers.
    pub fn to_waypoints(
        &self,
        max_forward_speed: f64,
        decimals: i32,
    ) -> Result<WaypointSet, WaypointError> {
        let k = 10f64.powi(decimals);
        let rounded: Vec<Vec3> = self
            .points
            .iter()
            .map(|p| p.map(|c| (c * k).round() / k + 0.0))
            .collect();
        WaypointSet::from_points(&rounded, max_forward_speed)
    }
}
