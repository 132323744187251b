//! The NHTSA injury risk curves, as an indication (they are fitted to dummy and cadaver tests;
//! applied to this model's 3-mass occupant they are not a prediction):
//!
//! * head, HIC15: `P(AIS 2+) = Φ((ln HIC15 − 6.96352) / 0.84664)`,
//!   `P(AIS 3+) = Φ((ln HIC15 − 7.45231) / 0.73998)` (Φ the standard normal distribution);
//! * neck, Nij: `P(AIS 3+) = 1 / (1 + exp(3.2269 − 1.9688 Nij))`.
//!
//! Source: NHTSA, "Consumer Information; New Car Assessment Program", Federal Register 73 (134),
//! 40016-40050, July 11, 2008 (docket NHTSA-2006-26555), the frontal NCAP risk curves (the HIC15
//! curves after Mertz, Prasad, Irwin 1997 / Eppinger et al. 1999).

/// Where the curves come from (for reports).
pub const SOURCE: &str = "NHTSA, Consumer Information; New Car Assessment Program, Federal \
    Register 73 (134), 40016-40050, July 11, 2008 (docket NHTSA-2006-26555)";

/// The complementary error function, |relative error| < 1.2e-7 (Numerical Recipes, erfcc).
fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let r = t
        * (-z * z - 1.26551223
            + t * (1.00002368
                + t * (0.37409196
                    + t * (0.09678418
                        + t * (-0.18628806
                            + t * (0.27886807
                                + t * (-1.13520398
                                    + t * (1.48851587 + t * (-0.82215223 + t * 0.17087277)))))))))
            .exp();
    if x >= 0.0 {
        r
    } else {
        2.0 - r
    }
}

/// The standard normal distribution function Φ.
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * erfc(-x / std::f64::consts::SQRT_2)
}

fn lognormal(h: f64, mu: f64, sigma: f64) -> f64 {
    if h <= 0.0 {
        0.0
    } else {
        normal_cdf((h.ln() - mu) / sigma)
    }
}

/// Probability of an AIS 2+ head injury at `hic15`.
pub fn hic15_ais2(hic15: f64) -> f64 {
    lognormal(hic15, 6.96352, 0.84664)
}

/// Probability of an AIS 3+ head injury at `hic15`.
pub fn hic15_ais3(hic15: f64) -> f64 {
    lognormal(hic15, 7.45231, 0.73998)
}

/// Probability of an AIS 3+ neck injury at `nij`.
pub fn nij_ais3(nij: f64) -> f64 {
    1.0 / (1.0 + (3.2269 - 1.9688 * nij).exp())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn curves_at_known_points() {
        // Φ at 0 and ±1.96
        assert!((normal_cdf(0.0) - 0.5).abs() < 1e-7);
        assert!((normal_cdf(1.959963985) - 0.975).abs() < 1e-7);
        assert!((normal_cdf(-1.959963985) - 0.025).abs() < 1e-7);
        // HIC15 = 700 (the FMVSS 208 limit): about 31 % AIS 2+, 11 % AIS 3+
        assert!(
            (hic15_ais2(700.0) - 0.313).abs() < 1e-3,
            "{}",
            hic15_ais2(700.0)
        );
        assert!(
            (hic15_ais3(700.0) - 0.112).abs() < 1e-3,
            "{}",
            hic15_ais3(700.0)
        );
        // Nij = 1 (the limit): 22 % AIS 3+
        assert!((nij_ais3(1.0) - 0.221).abs() < 1e-3, "{}", nij_ais3(1.0));
        assert_eq!(hic15_ais2(0.0), 0.0);
    }
}
