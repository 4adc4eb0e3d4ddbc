//! Planar serial arm of `N` revolute links: the Lagrange dynamics
//!
//! ```text
//! M(q) q̈ + C(q, q̇) q̇ + B q̇ + G(q) = τ
//! ```
//!
//! of seed 000, eq. (1) and Sec. V, eqs. (54)-(55), for any number of links (the excavator's
//! boom, stick and bucket; seed 001's two-link manipulator; seed 003's boom alone).
//!
//! **Frames.** The plane is `(x, z)`: `x` forward, `z` up, gravity along `−z`. Joint 1 sits at
//! the origin of the base frame (body 0). The joint angles are relative: `q_1` is link 1's angle
//! from the `x` axis, `q_i` (i > 1) link i's angle from link i−1, counter-clockwise positive, so
//! link i's absolute angle is `θ_i = q_1 + … + q_i`. Link i's frame (body i) has its origin at
//! joint i, its `x` axis along the link towards joint i+1 (or the tip) and its `z` axis the
//! counter-clockwise normal; in the pose `q = 0` every link frame is parallel to the base frame.
//! The centre of mass of link i is the point `com_i` of that frame (seed 000 gives none: the
//! plant's default is mid-link, `(L_i/2, 0)`).
//!
//! **Eq. (54)**, `M = Σ_i (m_i J_v⁽ⁱ⁾ᵀ J_v⁽ⁱ⁾ + I_i J_ω⁽ⁱ⁾ᵀ J_ω⁽ⁱ⁾)`, with `I_i` the inertia about
//! the centre of mass and, for a point `p` moving with link i, the velocity Jacobian column
//! `∂p/∂q_k = ẑ × (p − o_k)` (k ≤ i, `o_k` the position of joint k), and `J_ω⁽ⁱ⁾ = [1 … 1 0 … 0]`
//! (i ones). Because `ẑ ×` preserves dot products this is
//!
//! ```text
//! M_kl = Σ_{i ≥ max(k,l)} [ m_i (c_i − o_k)·(c_i − o_l) + I_i ]          (c_i: centre of mass i)
//! ```
//!
//! **Coriolis/centrifugal matrix.** Eq. (54) prints `C_ij = dM_ij/dt − ½ Σ_k ∂M_jk/∂θ_i θ̇_k`;
//! that matrix gives the right vector `C q̇ = Ṁ q̇ − ½ ∂(q̇ᵀ M q̇)/∂q`, but `Ṁ − 2C` is then not
//! skew-symmetric (the property the passivity-based controllers rely on). This module uses the
//! Christoffel symbols, `C_kj = Σ_l ½ (∂M_kj/∂q_l + ∂M_kl/∂q_j − ∂M_jl/∂q_k) q̇_l`, which give the
//! same `C q̇` and a skew-symmetric `Ṁ − 2C` (tested below, against the printed form too).
//! For the right-hand side only the vector `C q̇` is needed; it is computed without the matrix as
//! `Σ_i m_i J_v⁽ⁱ⁾ᵀ a_i`, `a_i` the velocity-product (centripetal) acceleration of `c_i`
//! (`J_ω` is constant in the plane, so the rotational part contributes nothing).
//!
//! **Gravity**, eq. (54) `G_i = ∂P/∂θ_i` with `P = Σ_j m_j g z_cj`:
//! `G_k = g Σ_{i ≥ k} m_i (c_i − o_k)_x`, the weights' moments about joint k.
//!
//! Everything is closed-form over fixed-size `nalgebra` types: no allocation, no iteration.

use nalgebra::{SMatrix, SVector, Vector2};

/// A point or vector of the plane, `(x, z)` (m).
pub type Vec2 = Vector2<f64>;

/// One rigid link.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Link {
    /// Distance from this link's joint to the next joint, or to the tip for the last link (m).
    pub length: f64,
    /// Mass (kg).
    pub mass: f64,
    /// Moment of inertia about the centre of mass, about the axis normal to the plane (kg m²).
    pub inertia: f64,
    /// Centre of mass in the link frame, `[along, across]` (m).
    pub com: [f64; 2],
}

/// A planar serial arm of `N` links on revolute joints.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arm<const N: usize> {
    pub links: [Link; N],
    /// Gravitational acceleration, acting along −z (m/s²).
    pub gravity: f64,
}

/// The positions of one configuration `q`, from which every matrix of the dynamics follows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose<const N: usize> {
    /// Absolute link angles `θ_i = q_1 + … + q_i` (rad).
    pub theta: [f64; N],
    /// `(cos θ_i, sin θ_i)`.
    pub rot: [(f64, f64); N],
    /// Joint positions `o_i` (m): `joints[0]` is the base origin.
    pub joints: [Vec2; N],
    /// The end of the last link (m).
    pub tip: Vec2,
    /// Centres of mass `c_i` (m).
    pub com: [Vec2; N],
}

/// `ẑ × v`: `v` turned by +90°.
#[inline]
pub fn perp(v: Vec2) -> Vec2 {
    Vec2::new(-v.y, v.x)
}

/// The scalar cross product `a × b = a_x b_z − a_z b_x` (= `perp(a) · b`).
#[inline]
pub fn cross(a: Vec2, b: Vec2) -> f64 {
    a.x * b.y - a.y * b.x
}

impl<const N: usize> Pose<N> {
    /// The base-frame position of `local`, a point fixed to `body` (0 = base, i = link i;
    /// `body` must not exceed N, which [`crate::hinge`] checks before it calls this).
    pub fn point(&self, body: usize, local: [f64; 2]) -> Vec2 {
        if body == 0 {
            return Vec2::new(local[0], local[1]);
        }
        let (c, s) = self.rot[body - 1];
        self.joints[body - 1] + Vec2::new(c * local[0] - s * local[1], s * local[0] + c * local[1])
    }

    /// `∂p/∂q` (2×N) of the base-frame point `p` moving with `body`: column k (joint k+1) is
    /// `ẑ × (p − o_k)` for the joints between the base and the body, zero beyond.
    pub fn point_jacobian(&self, body: usize, p: Vec2) -> SMatrix<f64, 2, N> {
        let mut j = SMatrix::<f64, 2, N>::zeros();
        for k in 0..body.min(N) {
            let c = perp(p - self.joints[k]);
            j[(0, k)] = c.x;
            j[(1, k)] = c.y;
        }
        j
    }
}

impl<const N: usize> Arm<N> {
    /// Forward kinematics of the configuration `q` (rad).
    pub fn pose(&self, q: &SVector<f64, N>) -> Pose<N> {
        let mut theta = [0.0; N];
        let mut rot = [(1.0, 0.0); N];
        let mut joints = [Vec2::zeros(); N];
        let mut com = [Vec2::zeros(); N];
        let mut o = Vec2::zeros();
        let mut th = 0.0;
        for i in 0..N {
            th += q[i];
            let (s, c) = th.sin_cos();
            theta[i] = th;
            rot[i] = (c, s);
            joints[i] = o;
            let r = self.links[i].com;
            com[i] = o + Vec2::new(c * r[0] - s * r[1], s * r[0] + c * r[1]);
            o += self.links[i].length * Vec2::new(c, s);
        }
        Pose {
            theta,
            rot,
            joints,
            tip: o,
            com,
        }
    }

    /// The inertia matrix `M(q)` of eq. (54), symmetric positive definite (kg m²).
    pub fn mass_matrix(&self, pose: &Pose<N>) -> SMatrix<f64, N, N> {
        let mut m = SMatrix::<f64, N, N>::zeros();
        for i in 0..N {
            let (mi, ii, c) = (self.links[i].mass, self.links[i].inertia, pose.com[i]);
            for k in 0..=i {
                let rk = c - pose.joints[k];
                for l in 0..=k {
                    let v = mi * rk.dot(&(c - pose.joints[l])) + ii;
                    m[(k, l)] += v;
                    if l != k {
                        m[(l, k)] += v;
                    }
                }
            }
        }
        m
    }

    /// `∂M/∂q_j` for every joint j (kg m²/rad), from
    /// `∂(c_i − o_k)/∂q_j = ẑ × (c_i − o_max(j,k))` for j ≤ i (zero for j > i).
    pub fn mass_matrix_partials(&self, pose: &Pose<N>) -> [SMatrix<f64, N, N>; N] {
        let mut d = [SMatrix::<f64, N, N>::zeros(); N];
        for (j, dj) in d.iter_mut().enumerate() {
            for i in j..N {
                let (mi, c) = (self.links[i].mass, pose.com[i]);
                for k in 0..=i {
                    for l in 0..=i {
                        let rk = c - pose.joints[k];
                        let rl = c - pose.joints[l];
                        let dk = perp(c - pose.joints[j.max(k)]);
                        let dl = perp(c - pose.joints[j.max(l)]);
                        dj[(k, l)] += mi * (dk.dot(&rl) + rk.dot(&dl));
                    }
                }
            }
        }
        d
    }

    /// `dM/dt = Σ_j ∂M/∂q_j q̇_j`.
    pub fn mass_matrix_rate(&self, pose: &Pose<N>, qd: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        let d = self.mass_matrix_partials(pose);
        let mut r = SMatrix::<f64, N, N>::zeros();
        for j in 0..N {
            r += d[j] * qd[j];
        }
        r
    }

    /// The Coriolis/centrifugal matrix `C(q, q̇)` from the Christoffel symbols (N m s/rad); see
    /// the [module docs](self) for why not the printed form of eq. (54).
    pub fn coriolis_matrix(&self, pose: &Pose<N>, qd: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        let d = self.mass_matrix_partials(pose);
        let mut c = SMatrix::<f64, N, N>::zeros();
        for k in 0..N {
            for j in 0..N {
                let mut s = 0.0;
                for l in 0..N {
                    s += 0.5 * (d[l][(k, j)] + d[j][(k, l)] - d[k][(j, l)]) * qd[l];
                }
                c[(k, j)] = s;
            }
        }
        c
    }

    /// The vector `C(q, q̇) q̇` (N m) without forming `C`: `Σ_i m_i J_v⁽ⁱ⁾ᵀ a_i`, with the
    /// centripetal acceleration of centre of mass i
    /// `a_i = −Σ_{j<i} L_j e(θ_j) Ω_j² − R(θ_i) com_i Ω_i²`, `Ω_j = q̇_1 + … + q̇_j` the absolute
    /// angular velocity of link j.
    pub fn velocity_torques(&self, pose: &Pose<N>, qd: &SVector<f64, N>) -> SVector<f64, N> {
        let mut h = SVector::<f64, N>::zeros();
        // Velocity-product acceleration of joint i's origin, accumulated along the chain.
        let mut a_joint = Vec2::zeros();
        let mut omega = 0.0;
        for i in 0..N {
            omega += qd[i];
            let w2 = omega * omega;
            let c = pose.com[i];
            let a = a_joint - (c - pose.joints[i]) * w2;
            let mi = self.links[i].mass;
            for k in 0..=i {
                h[k] += mi * perp(c - pose.joints[k]).dot(&a);
            }
            let next = if i + 1 < N {
                pose.joints[i + 1]
            } else {
                pose.tip
            };
            a_joint -= (next - pose.joints[i]) * w2;
        }
        h
    }

    /// The gravity vector `G(q)` of eq. (54) (N m): `G_k = g Σ_{i ≥ k} m_i (c_i − o_k)_x`.
    pub fn gravity_torques(&self, pose: &Pose<N>) -> SVector<f64, N> {
        let mut g = SVector::<f64, N>::zeros();
        for k in 0..N {
            for i in k..N {
                g[k] += self.gravity * self.links[i].mass * (pose.com[i].x - pose.joints[k].x);
            }
        }
        g
    }

    /// Kinetic energy `½ q̇ᵀ M q̇` (J).
    pub fn kinetic_energy(&self, pose: &Pose<N>, qd: &SVector<f64, N>) -> f64 {
        0.5 * qd.dot(&(self.mass_matrix(pose) * qd))
    }

    /// Potential energy `Σ m_i g z_ci` (J), zero at the height of joint 1.
    pub fn potential_energy(&self, pose: &Pose<N>) -> f64 {
        (0..N)
            .map(|i| self.links[i].mass * self.gravity * pose.com[i].y)
            .sum()
    }

    /// The joint accelerations `q̈ = M⁻¹ (τ − C q̇ − B q̇ − G)` for the joint torques `tau` and the
    /// viscous joint friction coefficients `damping` (N m s/rad); `None` if `M` is not positive
    /// definite (non-physical parameters).
    pub fn accelerations(
        &self,
        pose: &Pose<N>,
        qd: &SVector<f64, N>,
        tau: &SVector<f64, N>,
        damping: &SVector<f64, N>,
    ) -> Option<SVector<f64, N>> {
        let rhs = tau
            - self.velocity_torques(pose, qd)
            - damping.component_mul(qd)
            - self.gravity_torques(pose);
        self.mass_matrix(pose).cholesky().map(|ch| ch.solve(&rhs))
    }
}

impl Link {
    /// The composite rigid body of this link and a point mass `mass` (kg) fixed at `at` (link
    /// frame, m): mass `m + m_p`, centre of mass the weighted mean, inertia about it by the
    /// parallel-axis theorem. Seed 001's payload (a 20 kg sandbag at the bucket teeth) is such a
    /// point mass on the last link.
    pub fn with_point_mass(self, mass: f64, at: [f64; 2]) -> Link {
        let total = self.mass + mass;
        if total.is_nan() || total <= 0.0 {
            return self;
        }
        let c = [
            (self.mass * self.com[0] + mass * at[0]) / total,
            (self.mass * self.com[1] + mass * at[1]) / total,
        ];
        let d2 = |p: [f64; 2]| (p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2);
        Link {
            length: self.length,
            mass: total,
            inertia: self.inertia + self.mass * d2(self.com) + mass * d2(at),
            com: c,
        }
    }
}

/// `M`, `C q̇` and `G` of the first two joints of a three-link arm whose third joint is locked
/// (seed 001: boom and arm move, the bucket is held at a fixed angle). With `q̇_3 = q̈_3 = 0` the
/// locking torque acts on joint 3 only, so the first two rows of eq. (1) are the 2×2 upper-left
/// block of `M` and the first two entries of `C q̇` and `G`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoJoint {
    pub pose: Pose<3>,
    /// Inertia matrix (kg m²).
    pub m: nalgebra::Matrix2<f64>,
    /// Coriolis and centrifugal torques `C(q, q̇) q̇` (N m).
    pub c_qd: nalgebra::Vector2<f64>,
    /// Gravity torques `G(q)` (N m).
    pub g: nalgebra::Vector2<f64>,
}

impl Arm<3> {
    /// [`TwoJoint`] at the joint angles `q` (rad) and rates `qd` (rad/s), the third joint
    /// locked at `q3` (rad).
    pub fn two_joint(&self, q: [f64; 2], qd: [f64; 2], q3: f64) -> TwoJoint {
        let pose = self.pose(&SVector::<f64, 3>::new(q[0], q[1], q3));
        let m3 = self.mass_matrix(&pose);
        let h = self.velocity_torques(&pose, &SVector::<f64, 3>::new(qd[0], qd[1], 0.0));
        let g = self.gravity_torques(&pose);
        TwoJoint {
            pose,
            m: m3.fixed_view::<2, 2>(0, 0).into_owned(),
            c_qd: nalgebra::Vector2::new(h[0], h[1]),
            g: nalgebra::Vector2::new(g[0], g[1]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate;

    /// Three links with off-axis centres of mass (the general case the formulas must cover).
    fn arm3() -> Arm<3> {
        Arm {
            links: [
                Link {
                    length: 4.24,
                    mass: 762.0,
                    inertia: 1336.0,
                    com: [1.9, 0.35],
                },
                Link {
                    length: 3.09,
                    mass: 1621.0,
                    inertia: 2052.0,
                    com: [1.2, -0.2],
                },
                Link {
                    length: 1.34,
                    mass: 344.0,
                    inertia: 83.0,
                    com: [0.6, 0.25],
                },
            ],
            gravity: 9.81,
        }
    }

    fn v3(a: f64, b: f64, c: f64) -> SVector<f64, 3> {
        SVector::<f64, 3>::new(a, b, c)
    }

    /// One link: `M = m |r|² + I`, `G = m g (r rotated)_x`.
    #[test]
    fn pendulum() {
        let arm = Arm {
            links: [Link {
                length: 2.0,
                mass: 3.0,
                inertia: 0.5,
                com: [1.0, 0.2],
            }],
            gravity: 9.81,
        };
        let q = SVector::<f64, 1>::new(0.3);
        let p = arm.pose(&q);
        let m = arm.mass_matrix(&p)[(0, 0)];
        assert!((m - (3.0 * (1.0 + 0.04) + 0.5)).abs() < 1e-12);
        let g = arm.gravity_torques(&p)[0];
        let x = 0.3f64.cos() * 1.0 - 0.3f64.sin() * 0.2;
        assert!((g - 3.0 * 9.81 * x).abs() < 1e-12);
        assert!((p.tip - Vec2::new(2.0 * 0.3f64.cos(), 2.0 * 0.3f64.sin())).norm() < 1e-15);
    }

    /// The textbook two-link arm (centres of mass on the link axes): `M11 = m1 a1² + I1 +
    /// m2 (L1² + a2² + 2 L1 a2 cos q2) + I2`, `M12 = m2 (a2² + L1 a2 cos q2) + I2`,
    /// `M22 = m2 a2² + I2`; with `h = −m2 L1 a2 sin q2`,
    /// `C = [[h q̇2, h (q̇1 + q̇2)], [−h q̇1, 0]]`;
    /// `G1 = (m1 a1 + m2 L1) g cos q1 + m2 a2 g cos(q1 + q2)`, `G2 = m2 a2 g cos(q1 + q2)`.
    #[test]
    fn two_link_closed_form() {
        let (l1, a1, a2, m1, m2, i1, i2) = (1.3, 0.6, 0.45, 8.0, 5.0, 0.9, 0.4);
        let arm = Arm {
            links: [
                Link {
                    length: l1,
                    mass: m1,
                    inertia: i1,
                    com: [a1, 0.0],
                },
                Link {
                    length: 0.9,
                    mass: m2,
                    inertia: i2,
                    com: [a2, 0.0],
                },
            ],
            gravity: 9.81,
        };
        let (q1, q2, w1, w2) = (0.4, -1.1, 0.7, -1.9);
        let q = SVector::<f64, 2>::new(q1, q2);
        let qd = SVector::<f64, 2>::new(w1, w2);
        let p = arm.pose(&q);
        let m = arm.mass_matrix(&p);
        let m11 = m1 * a1 * a1 + i1 + m2 * (l1 * l1 + a2 * a2 + 2.0 * l1 * a2 * q2.cos()) + i2;
        let m12 = m2 * (a2 * a2 + l1 * a2 * q2.cos()) + i2;
        let m22 = m2 * a2 * a2 + i2;
        assert!((m[(0, 0)] - m11).abs() < 1e-12);
        assert!((m[(0, 1)] - m12).abs() < 1e-12 && (m[(1, 0)] - m12).abs() < 1e-12);
        assert!((m[(1, 1)] - m22).abs() < 1e-12);
        let h = -m2 * l1 * a2 * q2.sin();
        let c = arm.coriolis_matrix(&p, &qd);
        let expect = SMatrix::<f64, 2, 2>::new(h * w2, h * (w1 + w2), -h * w1, 0.0);
        assert!((c - expect).abs().max() < 1e-12, "{c} vs {expect}");
        let g = arm.gravity_torques(&p);
        let g2 = m2 * a2 * 9.81 * (q1 + q2).cos();
        let g1 = (m1 * a1 + m2 * l1) * 9.81 * q1.cos() + g2;
        assert!((g[0] - g1).abs() < 1e-12 && (g[1] - g2).abs() < 1e-12);
    }

    /// ∂M/∂q against central differences of M, and G against the gradient of the potential.
    #[test]
    fn partials_match_finite_differences() {
        let arm = arm3();
        let q = v3(0.5, -1.2, -0.4);
        let p = arm.pose(&q);
        let d = arm.mass_matrix_partials(&p);
        let g = arm.gravity_torques(&p);
        let h = 1e-6;
        for j in 0..3 {
            let mut qp = q;
            let mut qm = q;
            qp[j] += h;
            qm[j] -= h;
            let (pp, pm) = (arm.pose(&qp), arm.pose(&qm));
            let fd = (arm.mass_matrix(&pp) - arm.mass_matrix(&pm)) / (2.0 * h);
            assert!((fd - d[j]).abs().max() < 1e-5, "j = {j}: {fd} vs {}", d[j]);
            let fd_g = (arm.potential_energy(&pp) - arm.potential_energy(&pm)) / (2.0 * h);
            assert!(
                (fd_g - g[j]).abs() < 1e-5 * g.abs().max(),
                "{fd_g} vs {}",
                g[j]
            );
        }
        // M does not depend on the first joint angle (rotating the whole arm).
        assert!(d[0].abs().max() < 1e-9);
    }

    /// `C q̇` from the Christoffel matrix, from the centripetal accelerations and from the
    /// printed form of eq. (54) agree; `Ṁ − 2C` is skew-symmetric for the Christoffel matrix
    /// (and is not for the printed one); M is symmetric positive definite.
    #[test]
    fn coriolis_forms_and_skew_symmetry() {
        let arm = arm3();
        for (q, qd) in [
            (v3(0.5, -1.2, -0.4), v3(0.3, -0.8, 1.5)),
            (v3(-0.2, -2.4, -1.5), v3(-1.0, 0.4, -2.0)),
        ] {
            let p = arm.pose(&q);
            let c = arm.coriolis_matrix(&p, &qd);
            let h = arm.velocity_torques(&p, &qd);
            assert!(
                (c * qd - h).abs().max() < 1e-9 * h.abs().max(),
                "{} {h}",
                c * qd
            );
            let md = arm.mass_matrix_rate(&p, &qd);
            let s = md - 2.0 * c;
            assert!((s + s.transpose()).abs().max() < 1e-9, "{s}");
            // The printed form C_ij = dM_ij/dt − ½ Σ_k ∂M_jk/∂q_i q̇_k.
            let d = arm.mass_matrix_partials(&p);
            let printed = SMatrix::<f64, 3, 3>::from_fn(|i, j| {
                md[(i, j)] - 0.5 * (0..3).map(|k| d[i][(j, k)] * qd[k]).sum::<f64>()
            });
            assert!((printed * qd - h).abs().max() < 1e-9 * h.abs().max());
            let sp = md - 2.0 * printed;
            assert!(
                (sp + sp.transpose()).abs().max() > 1.0,
                "printed form is not skew"
            );
            let m = arm.mass_matrix(&p);
            assert_eq!(m, m.transpose());
            assert!(m.cholesky().is_some());
        }
    }

    /// Unforced and frictionless, the total energy T + V is a constant of the motion: RK4 at
    /// 0.1 ms over 3 s of large swings keeps it to 1e-9 relative to the kinetic energy scale.
    #[test]
    fn energy_is_conserved_without_friction() {
        let arm = arm3();
        let zero = SVector::<f64, 3>::zeros();
        let rhs = |_t: f64, x: &[f64; 6]| {
            let q = v3(x[0], x[1], x[2]);
            let qd = v3(x[3], x[4], x[5]);
            let p = arm.pose(&q);
            let a = arm.accelerations(&p, &qd, &zero, &zero).unwrap();
            [x[3], x[4], x[5], a[0], a[1], a[2]]
        };
        let energy = |x: &[f64; 6]| {
            let p = arm.pose(&v3(x[0], x[1], x[2]));
            arm.kinetic_energy(&p, &v3(x[3], x[4], x[5])) + arm.potential_energy(&p)
        };
        let x0 = [0.5, -1.2, -0.4, 0.3, -0.8, 1.5];
        let e0 = energy(&x0);
        let x = integrate(&rhs, 0.0, &x0, 3.0, 1e-4).unwrap();
        let scale = 1.62e4 * 9.81; // the weight of the arm times a metre
        assert!(
            (energy(&x) - e0).abs() < 1e-9 * scale,
            "{} vs {e0}",
            energy(&x)
        );
        assert!((x[0] - x0[0]).abs() > 0.1, "the arm must actually swing");
    }

    /// A point mass merged into a link moves the centre of mass and the inertia so that the
    /// arm's M and G equal those of the link plus a separate point mass (a massless, zero-length
    /// fourth link carrying it); locking joint 3 leaves the 2×2 block of the free joints.
    #[test]
    fn point_mass_and_locked_joint() {
        let base = arm3();
        let mut merged = base;
        merged.links[2] = base.links[2].with_point_mass(20.0, [1.34, 0.0]);
        let carried = Arm {
            links: [
                base.links[0],
                base.links[1],
                base.links[2],
                Link {
                    length: 0.0,
                    mass: 20.0,
                    inertia: 0.0,
                    com: [0.0, 0.0],
                },
            ],
            gravity: base.gravity,
        };
        let q = v3(0.5, -1.2, -0.4);
        let q4 = SVector::<f64, 4>::new(0.5, -1.2, -0.4, 0.0);
        let (pm, pc) = (merged.pose(&q), carried.pose(&q4));
        let (mm, mc) = (merged.mass_matrix(&pm), carried.mass_matrix(&pc));
        assert!(
            (mm - mc.fixed_view::<3, 3>(0, 0)).abs().max() < 1e-9,
            "{mm} {mc}"
        );
        let (gm, gc) = (merged.gravity_torques(&pm), carried.gravity_torques(&pc));
        assert!((gm - gc.fixed_rows::<3>(0)).abs().max() < 1e-9);
        let two = merged.two_joint([0.5, -1.2], [0.3, -0.8], -0.4);
        assert_eq!(two.m, mm.fixed_view::<2, 2>(0, 0).into_owned());
        let h = merged.velocity_torques(&pm, &v3(0.3, -0.8, 0.0));
        assert!((two.c_qd[0] - h[0]).abs() < 1e-12 && (two.c_qd[1] - h[1]).abs() < 1e-12);
        assert_eq!(two.g[1], gm[1]);
    }
}
