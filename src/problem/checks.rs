//! Checks of the values given beside a problem (a command-line flag, a
//! Python argument): one check and one message each, used by the CLI and the
//! Python package alike.

use thiserror::Error;

use super::Problem;
use crate::fmt::num;

/// A value given beside a problem that the problem does not allow.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ArgumentError {
    /// `ω0` outside the range the touchdown inertia allows.
    #[error("{file}: {name} = {value}: expected a value in {ends} = [{lo}, {hi}] rad/s", value = num(*.value), lo = num(*.lo), hi = num(*.hi))]
    Omega0 {
        /// The problem's source.
        file: String,
        /// What the value was given as (`flag --omega0`, `omega0[3]`).
        name: String,
        /// The value given.
        value: f64,
        /// `"[H/Imax, H/Imin]"`, or `"[H/Imin, H/Imax]"` for a forward
        /// somersault (`H < 0`).
        ends: &'static str,
        /// Lowest allowed (rad/s).
        lo: f64,
        /// Highest allowed (rad/s).
        hi: f64,
    },
    /// `θ0` not a lean of the model's domain.
    #[error("{file}: {name} = {value}: expected a lean in (-π/2, π/2) rad", value = num(*.value))]
    Theta0 {
        /// The problem's source.
        file: String,
        /// What the value was given as.
        name: String,
        /// The value given.
        value: f64,
    },
}

impl Problem {
    /// `omega0_rad_s` clamped into [`Problem::omega0_range`] if it lies in
    /// it, or within 1e-12 of the larger end's magnitude outside it (the
    /// ends as printed to 12 significant figures; both ends are negative for
    /// a forward somersault); else an error naming it as `name`
    /// (paper, "Methods": `ω0 = H/Icm` with `Icm ∈ [Imin, Imax]`).
    pub fn check_omega0(&self, omega0_rad_s: f64, name: &str) -> Result<f64, ArgumentError> {
        let (lo, hi) = self.omega0_range();
        let slack = 1e-12 * lo.abs().max(hi.abs());
        let w = omega0_rad_s;
        if w.is_finite() && w >= lo - slack && w <= hi + slack {
            return Ok(w.clamp(lo, hi));
        }
        let ends = if self.dismount.angular_momentum_kg_m2_s < 0.0 {
            "[H/Imin, H/Imax]"
        } else {
            "[H/Imax, H/Imin]"
        };
        Err(ArgumentError::Omega0 {
            file: self.source.clone(),
            name: name.to_string(),
            value: w,
            ends,
            lo,
            hi,
        })
    }

    /// `theta0_rad` if it is a lean of the model's domain, `|θ0| < π/2`
    /// (docs/model.md §5.2); else an error naming it as `name`.
    pub fn check_theta0(&self, theta0_rad: f64, name: &str) -> Result<f64, ArgumentError> {
        if theta0_rad.is_finite() && theta0_rad.abs() < std::f64::consts::FRAC_PI_2 {
            Ok(theta0_rad)
        } else {
            Err(ArgumentError::Theta0 {
                file: self.source.clone(),
                name: name.to_string(),
                value: theta0_rad,
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A forward somersault's range is negative: its ends, and values
    /// within 1e-12 relative of them, are accepted (the slack was negative
    /// in Python's copy of this check, which refused both ends); a value
    /// 1e-9 relative beyond an end is refused, naming the forward order.
    #[test]
    fn a_forward_somersault_accepts_its_range_ends() {
        let mut p = Problem::builtin("paper-double").expect("built-in");
        p.dismount.angular_momentum_kg_m2_s = -p.dismount.angular_momentum_kg_m2_s;
        let (lo, hi) = p.omega0_range();
        assert!(lo < hi && hi < 0.0, "[{lo}, {hi}]");
        for end in [lo, hi] {
            assert_eq!(p.check_omega0(end, "omega0"), Ok(end));
        }
        // Within the slack outside each end: clamped onto it.
        assert_eq!(p.check_omega0(lo - 1e-13 * lo.abs(), "omega0"), Ok(lo));
        assert_eq!(p.check_omega0(hi + 1e-13 * hi.abs(), "omega0"), Ok(hi));
        let beyond = lo * (1.0 + 1e-9);
        let e = p
            .check_omega0(beyond, "omega0")
            .expect_err("beyond the end");
        assert!(e.to_string().contains("[H/Imin, H/Imax]"), "{e}");
        assert!(p.check_omega0(f64::NAN, "omega0").is_err());
    }

    /// The model's domain `|θ0| < π/2` (docs/model.md §5.2), its ends
    /// excluded.
    #[test]
    fn a_lean_must_lie_in_the_domain() {
        let p = Problem::builtin("paper-double").expect("built-in");
        assert_eq!(p.check_theta0(-0.2, "theta0"), Ok(-0.2));
        for bad in [std::f64::consts::FRAC_PI_2, -2.0, f64::INFINITY, f64::NAN] {
            let e = p.check_theta0(bad, "flag --theta0").expect_err("outside");
            assert!(e.to_string().contains("flag --theta0"), "{e}");
        }
    }
}
