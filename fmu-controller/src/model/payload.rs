//! Payload dynamics (Section 3.2.1, Eq. 16-20):
//! B_P(x_v) x_ddot + C_P(x_v, x_dot) x_dot - g_P(x_v) = J_R^T N t.
//!
//! x_dot = [p_dot; omega] in F_W, wrenches [force (N); moment about the origin of F_P (N m)] in F_W.
//! c_P = W R_P ^P c_P is the centre-of-mass offset in F_W.

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

use super::params::PayloadParams;
use super::rotation::skew;

impl PayloadParams {
    /// c_P in F_W (footnote 7).
    pub fn c_world(&self, r: &Matrix3<f64>) -> Vector3<f64> {
        r * self.c_p
    }

    /// Eq. 18: H_P = W R_P ^C I_C P R_W + m_P [c_P]_x [c_P]_x^T (inertia about the origin of F_P).
    pub fn h_p(&self, r: &Matrix3<f64>) -> Matrix3<f64> {
        let c = skew(&self.c_world(r));
        r * self.inertia_c * r.transpose() + self.mass * c * c.transpose()
    }

    /// Eq. 17: B_P = [m_P I, m_P [c_P]_x^T; m_P [c_P]_x, H_P].
    pub fn inertia_matrix(&self, r: &Matrix3<f64>) -> Matrix6<f64> {
        let c = skew(&self.c_world(r)) * self.mass;
        let mut b = Matrix6::zeros();
        b.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * self.mass));
        b.fixed_view_mut::<3, 3>(0, 3).copy_from(&c.transpose());
        b.fixed_view_mut::<3, 3>(3, 0).copy_from(&c);
        b.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.h_p(r));
        b
    }

    /// Eq. 19: C_P x_dot = [m_P [omega]_x [omega]_x c_P; [omega]_x H_P omega].
    pub fn coriolis(&self, r: &Matrix3<f64>, x_dot: &Vector6<f64>) -> Vector6<f64> {
        let omega: Vector3<f64> = x_dot.fixed_rows::<3>(3).into_owned();
        let c = self.c_world(r);
        let force = omega.cross(&omega.cross(&c)) * self.mass;
        let moment = omega.cross(&(self.h_p(r) * omega));
        Vector6::new(force.x, force.y, force.z, moment.x, moment.y, moment.z)
    }

    /// Eq. 20: g_P = [0, 0, -m_P g, -m_P c_y g, m_P c_x g, 0] (c_P in F_W).
    pub fn gravity(&self, r: &Matrix3<f64>, g: f64) -> Vector6<f64> {
        let c = self.c_world(r);
        let mg = self.mass * g;
        Vector6::new(0.0, 0.0, -mg, -mg * c.y, mg * c.x, 0.0)
    }

    /// Eq. 16 solved for x_ddot given the cable wrench J_R^T N t (and any external wrench added to it).
    /// `None` if B_P is singular (non-physical parameters).
    pub fn acceleration(
        &self,
        r: &Matrix3<f64>,
        x_dot: &Vector6<f64>,
        wrench: &Vector6<f64>,
        g: f64,
    ) -> Option<Vector6<f64>> {
        let rhs = wrench + self.gravity(r, g) - self.coriolis(r, x_dot);
        self.inertia_matrix(r).cholesky().map(|c| c.solve(&rhs))
    }
}
