//! The quintic interpolating B-spline: key points, end conditions, C⁴ continuity, derivatives
//! against finite differences, the Taylor form against de Boor and against an independent
//! Cox–de Boor basis, exact peaks and integrals, time scaling.

// Index loops over joints and derivative orders read like the formulas they check.
#![allow(clippy::needless_range_loop)]
use planner::bspline::{key_times, knot_vector, BSpline, Piecewise};
use planner::problem::trench_key_points;

/// Non-uniform intervals (s), deliberately uneven.
const H: [f64; 7] = [1.3, 0.45, 0.8, 2.1, 0.6, 1.05, 0.7];

fn spline() -> (BSpline, Piecewise) {
    let t = key_times(&H);
    let s = BSpline::interpolate(&t, &trench_key_points()).unwrap();
    let p = s.to_piecewise();
    (s, p)
}

/// Cox–de Boor recursion for `N_{i,p}(t)` (right-continuous; the last basis is 1 at the end).
fn basis(i: usize, p: usize, t: f64, u: &[f64]) -> f64 {
    if p == 0 {
        let last = u[u.len() - 1];
        if (u[i] <= t && t < u[i + 1]) || (t == last && u[i] < u[i + 1] && u[i + 1] == last) {
            return 1.0;
        }
        return 0.0;
    }
    let mut v = 0.0;
    let d1 = u[i + p] - u[i];
    if d1 > 0.0 {
        v += (t - u[i]) / d1 * basis(i, p - 1, t, u);
    }
    let d2 = u[i + p + 1] - u[i + 1];
    if d2 > 0.0 {
        v += (u[i + p + 1] - t) / d2 * basis(i + 1, p - 1, t, u);
    }
    v
}

#[test]
fn knot_vector_is_clamped_with_the_key_times_inside() {
    let t = key_times(&H);
    let u = knot_vector(&t);
    assert_eq!(u.len(), t.len() + 10);
    assert!(u[..6].iter().all(|&x| x == 0.0));
    assert_eq!(&u[6..12], &t[1..7]);
    assert!(u[12..].iter().all(|&x| x == t[7]));
    let (s, _) = spline();
    assert_eq!(s.ctrl.len(), t.len() + 4);
    // Clamped, zero end velocity and acceleration: the first and last three control points
    // coincide with the end key points.
    let kp = trench_key_points();
    for j in 0..3 {
        for c in &s.ctrl[..3] {
            assert!((c[j] - kp[0][j]).abs() < 1e-12);
        }
        for c in &s.ctrl[s.ctrl.len() - 3..] {
            assert!((c[j] - kp[7][j]).abs() < 1e-12);
        }
    }
}

#[test]
fn passes_through_the_key_points_at_the_key_times() {
    let (s, p) = spline();
    let kp = trench_key_points();
    for (k, &t) in s.times.iter().enumerate() {
        let d = s.derivatives(t, 0);
        for j in 0..3 {
            assert!((d[0][j] - kp[k][j]).abs() < 1e-12, "key {k} joint {j}");
            assert!(
                (p.eval(j, t)[0] - kp[k][j]).abs() < 1e-12,
                "key {k} joint {j}"
            );
            if k > 0 {
                assert!((p.eval_left_limit(j, k - 1)[0] - kp[k][j]).abs() < 1e-12);
            }
        }
    }
}

#[test]
fn starts_and_ends_at_rest() {
    let (s, p) = spline();
    let t_end = *s.times.last().unwrap();
    for j in 0..3 {
        for t in [0.0, t_end] {
            let e = p.eval(j, t);
            assert!(e[1].abs() < 1e-12, "velocity at {t}: {}", e[1]);
            assert!(e[2].abs() < 1e-12, "acceleration at {t}: {}", e[2]);
            let d = s.derivatives(t, 2);
            assert!(d[1][j].abs() < 1e-12 && d[2][j].abs() < 1e-12);
        }
        // And not trivially: it moves in between.
        assert!(p.eval(j, 0.5 * t_end)[1].abs() > 1e-3 || j == 0);
    }
}

#[test]
fn c4_continuous_at_every_interior_knot_but_not_c5() {
    let (s, p) = spline();
    let mut fifth_jumps = 0;
    for k in 1..s.times.len() - 1 {
        for j in 0..3 {
            let left = p.eval_left_limit(j, k - 1);
            let right = p.eval(j, s.times[k]);
            for order in 0..5 {
                let scale = 1.0 + left[order].abs();
                assert!(
                    (left[order] - right[order]).abs() < 1e-9 * scale,
                    "knot {k} joint {j} derivative {order}: {} vs {}",
                    left[order],
                    right[order]
                );
            }
            // Numerically, from the sides: values just left and right of the knot.
            let eps = 1e-7;
            let (a, b) = (p.eval(j, s.times[k] - eps), p.eval(j, s.times[k] + eps));
            for order in 0..5 {
                assert!((a[order] - b[order]).abs() < 1e-4 * (1.0 + a[order].abs()));
            }
            let c5l = p.coef[k - 1][j][5];
            let c5r = p.coef[k][j][5];
            if (c5l - c5r).abs() > 1e-6 * (c5l.abs() + c5r.abs()) {
                fifth_jumps += 1;
            }
        }
    }
    // A simple knot of a quintic: the fifth derivative jumps (otherwise it were one polynomial).
    assert!(fifth_jumps > 10, "{fifth_jumps}");
}

#[test]
fn derivatives_match_finite_differences() {
    let (s, p) = spline();
    let t_end = *s.times.last().unwrap();
    let h = 1e-5;
    for i in 1..60 {
        let t = t_end * i as f64 / 60.0 + 0.0123;
        if t + h >= t_end {
            continue;
        }
        for j in 0..3 {
            let (m, c, pl) = (p.eval(j, t - h), p.eval(j, t), p.eval(j, t + h));
            for order in 0..4 {
                let fd = (pl[order] - m[order]) / (2.0 * h);
                let exact = c[order + 1];
                assert!(
                    (fd - exact).abs() < 1e-6 * (1.0 + exact.abs()),
                    "t {t} joint {j} order {}: fd {fd} exact {exact}",
                    order + 1
                );
            }
        }
    }
}

#[test]
fn taylor_form_agrees_with_de_boor_and_with_the_cox_de_boor_basis() {
    let (s, p) = spline();
    let t_end = *s.times.last().unwrap();
    for i in 0..=97 {
        let t = t_end * i as f64 / 97.0;
        let d = s.derivatives(t, 5);
        for j in 0..3 {
            let e = p.eval(j, t);
            for order in 0..5 {
                assert!(
                    (e[order] - d[order][j]).abs() < 1e-9 * (1.0 + d[order][j].abs()),
                    "t {t} joint {j} order {order}"
                );
            }
            let q: f64 = (0..s.ctrl.len())
                .map(|c| basis(c, 5, t, &s.knots) * s.ctrl[c][j])
                .sum();
            assert!((q - e[0]).abs() < 1e-12, "t {t} joint {j}: {q} vs {}", e[0]);
        }
    }
    // Partition of unity of the independent basis.
    let sum: f64 = (0..s.ctrl.len()).map(|c| basis(c, 5, 3.3, &s.knots)).sum();
    assert!((sum - 1.0).abs() < 1e-14);
}

#[test]
fn peaks_are_exact_and_integrals_match_quadrature() {
    let (s, p) = spline();
    let t_end = *s.times.last().unwrap();
    let peaks = p.peaks();
    let ints = p.square_integrals();
    let n = 200_000;
    let dt = t_end / n as f64;
    for j in 0..3 {
        let mut sampled = [0.0f64; 3];
        let (mut ia, mut ij) = (0.0, 0.0);
        for i in 0..=n {
            let e = p.eval(j, i as f64 * dt);
            for k in 0..3 {
                sampled[k] = sampled[k].max(e[k + 1].abs());
            }
            // Trapezoid.
            let w = if i == 0 || i == n { 0.5 } else { 1.0 };
            ia += w * e[2] * e[2] * dt;
            ij += w * e[3] * e[3] * dt;
        }
        for k in 0..3 {
            assert!(
                peaks[j][k] >= sampled[k] * (1.0 - 1e-14),
                "joint {j} kind {k}"
            );
            assert!(
                peaks[j][k] - sampled[k] < 1e-6 * peaks[j][k],
                "joint {j} kind {k}: exact {} sampled {}",
                peaks[j][k],
                sampled[k]
            );
        }
        assert!((ints[j][0] - ia).abs() < 1e-6 * ia, "{} {ia}", ints[j][0]);
        assert!((ints[j][1] - ij).abs() < 1e-6 * ij, "{} {ij}", ints[j][1]);
    }
    let _ = s;
}

#[test]
fn stretching_time_scales_the_derivatives() {
    let kp = trench_key_points();
    let p1 = BSpline::interpolate(&key_times(&H), &kp)
        .unwrap()
        .to_piecewise();
    let s = 1.7;
    let h2: Vec<f64> = H.iter().map(|x| x * s).collect();
    let p2 = BSpline::interpolate(&key_times(&h2), &kp)
        .unwrap()
        .to_piecewise();
    let (a, b) = (p1.peaks(), p2.peaks());
    for j in 0..3 {
        assert!((b[j][0] - a[j][0] / s).abs() < 1e-12 * a[j][0]);
        assert!((b[j][1] - a[j][1] / (s * s)).abs() < 1e-11 * a[j][1]);
        assert!((b[j][2] - a[j][2] / (s * s * s)).abs() < 1e-11 * a[j][2]);
        let t = 2.345;
        assert!((p2.eval(j, t * s)[0] - p1.eval(j, t)[0]).abs() < 1e-12);
    }
}

#[test]
fn rejects_bad_key_times() {
    let kp = trench_key_points();
    assert!(BSpline::interpolate(&[0.0, 1.0], &kp).is_err());
    let mut t = key_times(&H);
    t[3] = t[2];
    assert!(BSpline::interpolate(&t, &kp).is_err());
}

/// Velocity, acceleration and jerk against finite differences of the position alone (central
/// stencils `(q₊ − q₋)/2δ`, `(q₊ − 2q + q₋)/δ²`, `(q₊₂ − 2q₊ + 2q₋ − q₋₂)/2δ³`, at 200
/// instants, on the deliberately uneven intervals). Their truncation errors are δ²/6 q⁽³⁾,
/// δ²/12 q⁽⁴⁾ and δ²/4 q⁽⁵⁾, and rounding adds about 1e-16/δ, 1e-16/δ², 1e-16/δ³; with
/// δ = 1e-4, 1e-4 and 1e-3 s the largest differences measured are 2.0e-8, 6.0e-8 and 3.0e-5
/// (rad/s, rad/s², rad/s³), against tolerances of 1e-7, 1e-6 and 1e-4, far below the
/// derivatives' scale (peaks of 0.1–1 rad/s, 0.1–1 rad/s², 1–10 rad/s³).
#[test]
fn derivatives_match_finite_differences_of_the_position() {
    let (s, p) = spline();
    let t_end = *s.times.last().unwrap();
    let mut worst = [0.0f64; 3];
    for i in 0..200 {
        let t = 2e-3 + (t_end - 4e-3) * (i as f64 + 0.37) / 200.0;
        for j in 0..3 {
            let q = |t: f64| p.eval(j, t)[0];
            let exact = p.eval(j, t);
            let d = 1e-4;
            let v = (q(t + d) - q(t - d)) / (2.0 * d);
            let a = (q(t + d) - 2.0 * q(t) + q(t - d)) / (d * d);
            let d = 1e-3;
            let jerk = (q(t + 2.0 * d) - 2.0 * q(t + d) + 2.0 * q(t - d) - q(t - 2.0 * d))
                / (2.0 * d * d * d);
            for (order, fd, tol) in [(1, v, 1e-7), (2, a, 1e-6), (3, jerk, 1e-4)] {
                let err = (fd - exact[order]).abs();
                worst[order - 1] = worst[order - 1].max(err);
                assert!(
                    err < tol,
                    "t {t} joint {j} order {order}: finite difference {fd}, spline {}",
                    exact[order]
                );
            }
        }
    }
    println!("largest differences (v, a, j): {worst:?}");
}
