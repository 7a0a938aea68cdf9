//! Bounds as messages show them: rounded inward to 6 significant figures,
//! so that a bound a refusal shows is itself allowed (issue 23, item 9).

use super::round6;

/// A lower bound as a message shows it: the least 6-significant-figure
/// number at or above `x`, so that the bound shown is itself allowed
/// (rounded inward; [`round6_down`] for an upper bound).
pub(crate) fn round6_up(x: f64) -> f64 {
    let mut r = round6(x);
    if !x.is_finite() || x == 0.0 {
        return r;
    }
    // One unit in the sixth significant figure of x.
    let unit = 10f64.powi(x.abs().log10().floor() as i32 - 5);
    for _ in 0..3 {
        if r >= x {
            return r;
        }
        r = round6(r + unit);
    }
    x
}

/// An upper bound as a message shows it: the greatest
/// 6-significant-figure number at or below `x` ([`round6_up`] mirrored).
pub(crate) fn round6_down(x: f64) -> f64 {
    -round6_up(-x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The flight example's |H| bounds (1 rad/s × 13.66769… kg m² and
    /// 40 rad/s × 4.57269… kg m², as its refusal computes them): shown
    /// inward, each at most one unit of the sixth figure away, and on the
    /// allowed side of the exact bound.
    #[test]
    fn bounds_round_inward() {
        for x in [
            13.667_693_2,
            182.907_71,
            0.000_123_456_7,
            5.0,
            99.999_999_9,
            1e-30,
        ] {
            let (up, down) = (round6_up(x), round6_down(x));
            assert!(up >= x && down <= x, "{x}: {up} {down}");
            let unit = 10f64.powi(x.log10().floor() as i32 - 5);
            assert!(
                up - x <= 1.000_001 * unit && x - down <= 1.000_001 * unit,
                "{x}"
            );
            // Six figures: the shown text parses back to the same number.
            assert_eq!(format!("{up}").parse::<f64>().ok(), Some(up));
        }
        assert_eq!(round6_up(13.667_693_2), 13.6677);
        assert_eq!(round6_down(13.667_693_2), 13.6676);
        assert_eq!(round6_down(182.907_71), 182.907);
        assert_eq!(round6_up(5.0), 5.0);
        assert_eq!(round6_down(-13.667_693_2), -13.6677);
    }
}
