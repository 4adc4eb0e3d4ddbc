//! Small signal elements: sign, saturation, dead zone, first-order lag.
//!
//! None of these panic: unlike `f64::clamp`, [`saturate`] accepts any bounds, and NaN passes
//! through unchanged so that the caller's finiteness check sees it.

/// The sign function of seed 002, eq. (4): `1` for `x > 0`, `0` for `x = 0`, `-1` for `x < 0`.
/// (`f64::signum` returns `1` for `+0.0`, which is not what the paper writes.)
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// `x` limited to `[lo, hi]`. If `lo > hi` the upper bound wins for `x > hi` and the lower for
/// `x < lo`; it never panics. NaN stays NaN.
pub fn saturate(x: f64, lo: f64, hi: f64) -> f64 {
    if x > hi {
        hi
    } else if x < lo {
        lo
    } else {
        x
    }
}

/// How far `x` lies outside `[-half_width, half_width]`: `x - w` above, `x + w` below, `0`
/// inside. Used for end stops and pressure limits.
pub fn dead_zone(x: f64, half_width: f64) -> f64 {
    if x > half_width {
        x - half_width
    } else if x < -half_width {
        x + half_width
    } else {
        0.0
    }
}

/// Rate of a first-order lag `τ·ẏ = u - y`: `(u - y)/τ`, for use inside a state derivative.
/// `τ` must be positive; for `τ <= 0` (no lag) the rate is 0 and the caller should set
/// `y = u` instead.
pub fn lag_rate(y: f64, u: f64, tau: f64) -> f64 {
    if tau > 0.0 {
        (u - y) / tau
    } else {
        0.0
    }
}

/// Exact discrete step of the lag `τ·ẏ = u - y` over `dt` with `u` held:
/// `y + (u - y)·(1 - exp(-dt/τ))`. `τ <= 0` returns `u` (no lag).
pub fn lag_step(y: f64, u: f64, tau: f64, dt: f64) -> f64 {
    if tau > 0.0 {
        y + (u - y) * (-(-dt / tau).exp_m1())
    } else {
        u
    }
}

/// Seeded, counter-based uniform noise in `[-1, 1)`: a SplitMix64 hash of `(seed, sample,
/// channel)`. No generator state: the value of a sample depends only on its three keys, so a
/// plant that keys it by its communication point reproduces the same noise after an FMU state
/// is restored, whatever happened in between. Used for the seeded sensor noise of the plants
/// (seed 001: ±0.5 mm position, ±0.07 MPa pressure); the caller scales it to its amplitude.
pub fn uniform_noise(seed: u64, sample: u64, channel: u64) -> f64 {
    let mix = |mut z: u64| {
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    };
    let golden = 0x9e37_79b9_7f4a_7c15_u64;
    let z = mix(mix(mix(seed.wrapping_add(golden)) ^ sample.wrapping_mul(golden)) ^ channel);
    // The top 53 bits as a fraction in [0, 1), mapped to [-1, 1).
    (z >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sign_follows_eq_4() {
        assert_eq!(sign(2.0), 1.0);
        assert_eq!(sign(-1e-300), -1.0);
        assert_eq!(sign(0.0), 0.0);
        assert_eq!(sign(-0.0), 0.0);
    }

    #[test]
    fn saturation_never_panics() {
        assert_eq!(saturate(12.0, -10.0, 10.0), 10.0);
        assert_eq!(saturate(-12.0, -10.0, 10.0), -10.0);
        assert_eq!(saturate(3.0, -10.0, 10.0), 3.0);
        assert_eq!(saturate(3.0, 5.0, 1.0), 1.0);
        assert!(saturate(f64::NAN, -1.0, 1.0).is_nan());
    }

    #[test]
    fn dead_zone_is_zero_inside() {
        assert_eq!(dead_zone(0.5, 1.0), 0.0);
        assert_eq!(dead_zone(1.5, 1.0), 0.5);
        assert_eq!(dead_zone(-1.5, 1.0), -0.5);
    }

    #[test]
    fn lag_step_matches_the_exponential() {
        let y = lag_step(0.0, 1.0, 0.01, 0.01);
        assert!((y - (1.0 - (-1.0f64).exp())).abs() < 1e-15);
        assert_eq!(lag_step(0.3, 1.0, 0.0, 0.01), 1.0);
        assert_eq!(lag_rate(0.0, 1.0, 0.5), 2.0);
        assert_eq!(lag_rate(0.0, 1.0, 0.0), 0.0);
    }

    /// Deterministic in its keys, inside [-1, 1), about uniform (mean ~0, variance ~1/3), and
    /// different for a different seed, sample or channel.
    #[test]
    fn uniform_noise_is_seeded_and_uniform() {
        assert_eq!(uniform_noise(7, 100, 2), uniform_noise(7, 100, 2));
        assert_ne!(uniform_noise(7, 100, 2), uniform_noise(8, 100, 2));
        assert_ne!(uniform_noise(7, 100, 2), uniform_noise(7, 101, 2));
        assert_ne!(uniform_noise(7, 100, 2), uniform_noise(7, 100, 3));
        let n = 100_000;
        let xs: Vec<f64> = (0..n).map(|k| uniform_noise(1, k, 0)).collect();
        assert!(xs.iter().all(|x| (-1.0..1.0).contains(x)));
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n as f64;
        assert!(mean.abs() < 0.01, "{mean}");
        assert!((var - 1.0 / 3.0).abs() < 0.01, "{var}");
        assert!(xs.iter().any(|x| *x > 0.99) && xs.iter().any(|x| *x < -0.99));
    }
}
