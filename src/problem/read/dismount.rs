//! Reading `[dismount]`: the angular momentum (with its ω0 range, docs/model.md
//! §4.1) and the release velocity; and the check joining `[model]` and
//! `[dismount]`, the body's turn during impact (docs/model.md §5.1).

use toml::Table;

use super::{as_f64, same_sign_range, show, Reader, DISMOUNT_KEYS};
use crate::fmt::num;
use crate::problem::bounds::{round6_down, round6_up};
use crate::problem::limits;
use crate::problem::{Dismount, Gymnast, ModelSettings, ProblemError};

impl Reader<'_> {
    pub(super) fn dismount(
        &self,
        t: &Table,
        g: &Gymnast,
        gravity: f64,
    ) -> Result<Dismount, ProblemError> {
        self.only(t, "dismount.", DISMOUNT_KEYS)?;
        let s = "dismount";
        // ω0 = H / Icm is largest at inertia_min, smallest at inertia_max.
        let imin = g.inertia_min_kg_m2;
        let h_max = limits::OMEGA0_MAX_RAD_S * imin;
        let h_min = limits::OMEGA0_MIN_RAD_S * g.inertia_max_kg_m2;
        let h = self.angular_momentum(
            t,
            "dismount",
            "angular_momentum_kg_m2_s",
            [h_min, h_max],
            ["inertia_max_kg_m2", "inertia_min_kg_m2"],
        )?;
        let range_key = "dismount.angular_momentum_range_kg_m2_s";
        let range = self.pair(
            t,
            range_key,
            "angular_momentum_range_kg_m2_s",
            |lo, hi| same_sign_range(lo, hi, h_min, h_max),
            &format!(
                "[lo, hi] of one sign, lo <= hi, |lo|, |hi| in [{}, {}] kg m²/s, positive backward (|H| / \
                 inertia_max_kg_m2 at least {} rad/s, |H| / inertia_min_kg_m2 at most {} rad/s)",
                num(round6_up(h_min)),
                num(round6_down(h_max)),
                num(limits::OMEGA0_MIN_RAD_S),
                num(limits::OMEGA0_MAX_RAD_S)
            ),
        )?;
        let one_of =
            "either dismount.angular_momentum_kg_m2_s or dismount.angular_momentum_range_kg_m2_s";
        let (h, range) = match (h, range) {
            (Some(h), None) => (h, None),
            (None, Some([lo, hi])) => (0.5 * (lo + hi), Some([lo, hi])),
            (Some(_), Some(_)) => {
                return Err(self.invalid(
                    range_key,
                    show(&t["angular_momentum_range_kg_m2_s"]),
                    &format!("{one_of}, not both"),
                ))
            }
            (None, None) => return Err(self.missing("dismount.angular_momentum_kg_m2_s", one_of)),
        };
        let vx0 = self.required(t, s, "vx0_m_s", "a velocity", &limits::VX0_M_S)?;
        let vy0 = self.number(
            t,
            s,
            "vy0_m_s",
            "a negative (falling) velocity",
            &limits::VY0_M_S,
        )?;
        let vyr = self.number(
            t,
            s,
            "release_vy_m_s",
            "a velocity",
            &limits::RELEASE_VY_M_S,
        )?;
        let tf = self.number(t, s, "flight_time_s", "a time", &limits::FLIGHT_TIME_S)?;
        let either =
            "either dismount.vy0_m_s, or dismount.release_vy_m_s with dismount.flight_time_s";
        let (vy0, release) = match (vy0, vyr, tf) {
            (Some(v), None, None) => (v, None),
            (None, Some(vyr), Some(tf)) => {
                let v = vyr - gravity * tf;
                if !limits::VY0_M_S.contains(v) {
                    return Err(self.invalid(
                        "dismount.flight_time_s",
                        num(tf),
                        &format!(
                            "a flight giving vy0 = release_vy_m_s - g t in {} (here {})",
                            limits::VY0_M_S.describe(),
                            num(v)
                        ),
                    ));
                }
                (v, Some([vyr, tf]))
            }
            (Some(_), _, _) => {
                let key = if vyr.is_some() {
                    "release_vy_m_s"
                } else {
                    "flight_time_s"
                };
                return Err(self.invalid(
                    &format!("dismount.{key}"),
                    "(given with vy0_m_s)",
                    either,
                ));
            }
            (None, Some(_), None) => return Err(self.missing("dismount.flight_time_s", either)),
            (None, None, Some(_)) => return Err(self.missing("dismount.release_vy_m_s", either)),
            (None, None, None) => return Err(self.missing("dismount.vy0_m_s", either)),
        };
        Ok(Dismount {
            angular_momentum_kg_m2_s: h,
            angular_momentum_range_kg_m2_s: range,
            vx0_m_s: vx0,
            vy0_m_s: vy0,
            release,
        })
    }

    /// An angular momentum (positive backward, negative forward) with
    /// `|H|` in `[h_min, h_max]`: [`limits::OMEGA0_MIN_RAD_S`] × the largest
    /// inertia and [`limits::OMEGA0_MAX_RAD_S`] × the smallest, named
    /// `names` (largest first).
    pub(super) fn angular_momentum(
        &self,
        t: &Table,
        section: &str,
        key: &str,
        [h_min, h_max]: [f64; 2],
        [imax_name, imin_name]: [&str; 2],
    ) -> Result<Option<f64>, ProblemError> {
        let dotted = format!("{section}.{key}");
        let allowed = format!(
            "a non-zero H, |H| in [{}, {}] kg m²/s, positive backward (|H| / {imax_name} at least {} rad/s, \
             |H| / {imin_name} at most {} rad/s)",
            num(round6_up(h_min)),
            num(round6_down(h_max)),
            num(limits::OMEGA0_MIN_RAD_S),
            num(limits::OMEGA0_MAX_RAD_S)
        );
        let Some(v) = t.get(key) else {
            return Ok(None);
        };
        let x = as_f64(v).ok_or_else(|| self.invalid(&dotted, show(v), &allowed))?;
        // h_min > 0 (an inertia times a rate), so this also refuses 0 and NaN.
        if !(h_min..=h_max).contains(&x.abs()) {
            return Err(self.invalid(&dotted, num(x), &allowed));
        }
        Ok(Some(x))
    }

    /// The body's turn during impact at the fastest touchdown rotation,
    /// `(H_max / inertia_min) · impact_duration_s / 2`, at most
    /// [`limits::IMPACT_TURN_MAX_RAD`].
    pub(super) fn impact_turn(
        &self,
        model: &ModelSettings,
        g: &Gymnast,
        d: &Dismount,
    ) -> Result<(), ProblemError> {
        // The largest |H| (a forward somersault's range is negative).
        let h_max = d
            .angular_momentum_range_kg_m2_s
            .map_or(d.angular_momentum_kg_m2_s.abs(), |[lo, hi]| {
                lo.abs().max(hi.abs())
            });
        let omega_max = h_max / g.inertia_min_kg_m2;
        let turn = omega_max * model.impact_duration_s / 2.0;
        if turn <= limits::IMPACT_TURN_MAX_RAD {
            return Ok(());
        }
        let short = |x: f64| num(crate::problem::round6(x));
        Err(self.invalid(
            "model.impact_duration_s",
            num(model.impact_duration_s),
            &format!(
                "at most {} s for this dismount: the body may turn at most {} rad during impact, \
                 and at its fastest touchdown rotation, H / inertia_min_kg_m2 = {} rad/s, it turns {} rad",
                num(round6_down(2.0 * limits::IMPACT_TURN_MAX_RAD / omega_max)),
                num(limits::IMPACT_TURN_MAX_RAD),
                short(omega_max),
                short(turn)
            ),
        ))
    }
}
