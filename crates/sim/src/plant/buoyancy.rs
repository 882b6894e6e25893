//! Gazebo's partial-submersion buoyancy (BuoyantObject.cc, plant-notes §4.2).

/// The submerged fraction of the volume at world height `z` of the body origin for a
/// bounding box of height `height`: 1 below z = −h/2, (|z| + h/2)/h up to the surface, and
/// 0 once the origin is above it (Gazebo's quirk: a jump from ½ to 0 at z = 0).
pub fn submerged_fraction(z: f64, height: f64) -> f64 {
    if z + 0.5 * height < 0.0 {
        1.0
    } else if z < 0.0 {
        (z.abs() + 0.5 * height) / height
    } else {
        0.0
    }
}
