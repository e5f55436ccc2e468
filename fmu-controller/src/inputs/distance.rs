//! Exact signed distance and direction from a point to an obstacle O_k of the world (boxes with
//! a yaw about the vertical, vertical cylinders, spheres; acts_interface::world), all in F_W.
//!
//! For a point c the signed distance `s(c)` is the Euclidean distance to the obstacle's surface,
//! negative inside. The direction `d` of Eq. 27-28 points from the point to the obstacle: it is
//! `-grad s(c)`, i.e. towards the closest surface point when outside and towards the inside
//! (opposite to the outward normal of the closest face) when inside. So `-U d` always pushes out.
//! Where the gradient is undefined (a sphere's centre, a cylinder's axis) a fixed direction is used.

use acts_interface::Obstacle;
use nalgebra::{Matrix3, Vector2, Vector3};

/// An obstacle in the form the distance queries need (rotation precomputed).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ObstacleShape {
    /// Box with centre, half extents (m) and world-from-box rotation (a yaw about z).
    Box {
        centre: Vector3<f64>,
        half_extents: Vector3<f64>,
        rotation: Matrix3<f64>,
    },
    /// Vertical cylinder: centre at mid-height, radius and half height (m).
    Cylinder {
        centre: Vector3<f64>,
        radius: f64,
        half_height: f64,
    },
    Sphere {
        centre: Vector3<f64>,
        radius: f64,
    },
}

/// Distance and direction from a point (or a sphere) to an obstacle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Proximity {
    /// Signed distance (m); for a sphere query, the clearance delta_jk (surface to surface).
    pub distance: f64,
    /// d_jk: unit vector from the shape towards the obstacle, F_W.
    pub direction: Vector3<f64>,
}

impl From<&Obstacle> for ObstacleShape {
    fn from(o: &Obstacle) -> Self {
        match o {
            Obstacle::Box {
                centre,
                half_extents,
                yaw,
            } => ObstacleShape::Box {
                centre: Vector3::from(*centre),
                half_extents: Vector3::from(*half_extents),
                rotation: *nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), *yaw).matrix(),
            },
            Obstacle::Cylinder {
                centre,
                radius,
                height,
            } => ObstacleShape::Cylinder {
                centre: Vector3::from(*centre),
                radius: *radius,
                half_height: 0.5 * height,
            },
            Obstacle::Sphere { centre, radius } => ObstacleShape::Sphere {
                centre: Vector3::from(*centre),
                radius: *radius,
            },
        }
    }
}

impl ObstacleShape {
    /// Signed distance from the point `c` (F_W) and the direction d from `c` to the obstacle.
    pub fn point_proximity(&self, c: &Vector3<f64>) -> Proximity {
        match self {
            ObstacleShape::Box {
                centre,
                half_extents,
                rotation,
            } => {
                let q = rotation.transpose() * (c - centre);
                let (distance, grad) = box_sdf(&q, half_extents);
                Proximity {
                    distance,
                    direction: -(rotation * grad),
                }
            }
            ObstacleShape::Cylinder {
                centre,
                radius,
                half_height,
            } => cylinder_proximity(&(c - centre), *radius, *half_height),
            ObstacleShape::Sphere { centre, radius } => {
                let v = c - centre;
                let r = v.norm();
                let grad = if r > 1e-12 { v / r } else { Vector3::z() };
                Proximity {
                    distance: r - radius,
                    direction: -grad,
                }
            }
        }
    }

    /// Clearance delta_jk between a sphere (centre `c`, radius `r`) and the obstacle, with d_jk.
    pub fn sphere_proximity(&self, c: &Vector3<f64>, r: f64) -> Proximity {
        let p = self.point_proximity(c);
        Proximity {
            distance: p.distance - r,
            ..p
        }
    }
}

/// Signed distance of an axis-aligned box (half extents `h`) at `q`, and its gradient.
fn box_sdf(q: &Vector3<f64>, h: &Vector3<f64>) -> (f64, Vector3<f64>) {
    let excess = q.abs() - h;
    let outside = excess.map(|e| e.max(0.0));
    let sign = q.map(|x| if x < 0.0 { -1.0 } else { 1.0 });
    let r = outside.norm();
    if r > 0.0 {
        return (r, outside.component_mul(&sign) / r);
    }
    // Inside (or on the surface): the nearest face is the one with the largest (least negative) excess.
    let axis = excess.imax();
    let mut grad = Vector3::zeros();
    if let (Some(g), Some(s)) = (grad.get_mut(axis), sign.get(axis)) {
        *g = *s;
    }
    (excess.max(), grad)
}

/// Vertical cylinder at the origin: the 2-D box of (radial, axial) coordinates.
fn cylinder_proximity(v: &Vector3<f64>, radius: f64, half_height: f64) -> Proximity {
    let rho = v.xy().norm();
    let radial = if rho > 1e-12 {
        Vector3::new(v.x / rho, v.y / rho, 0.0)
    } else {
        Vector3::x()
    };
    let axial = if v.z < 0.0 { -1.0 } else { 1.0 };
    let excess = Vector2::new(rho - radius, v.z.abs() - half_height);
    let outside = excess.map(|e| e.max(0.0));
    let r = outside.norm();
    let (distance, grad) = if r > 0.0 {
        (
            r,
            (radial * outside.x + Vector3::z() * (axial * outside.y)) / r,
        )
    } else if excess.x >= excess.y {
        (excess.x, radial)
    } else {
        (excess.y, Vector3::z() * axial)
    };
    Proximity {
        distance,
        direction: -grad,
    }
}
