//! Reading `[uncertainty]` (a problem without a flight, docs/model.md §6.2),
//! `[strategy]` and `[model]` (docs/model.md §5.1).

use toml::{Table, Value};

use super::{show, Reader};
use super::{FLIGHT_UNCERTAINTY_KEYS, MODEL_KEYS, STRATEGY_KEYS, UNCERTAINTY_KEYS};
use crate::balance::BalanceRule;
use crate::fmt::num;
use crate::problem::limits;
use crate::problem::Limit;
use crate::problem::{Gymnast, ModelSettings, ProblemError, Strategy, Uncertainty};

impl Reader<'_> {
    pub(super) fn uncertainty(&self, t: &Table, g: &Gymnast) -> Result<Uncertainty, ProblemError> {
        if let Some((k, v)) = t.iter().find(|(k, _)| {
            FLIGHT_UNCERTAINTY_KEYS.contains(&k.as_str()) && !UNCERTAINTY_KEYS.contains(&k.as_str())
        }) {
            return Err(self.invalid(
                &format!("uncertainty.{k}"),
                show(v),
                &format!(
                    "a [takeoff] section: this key is the spread of a flight's input, and the problem has no flight \
                     (without [takeoff] the keys are {})",
                    UNCERTAINTY_KEYS.join(", ")
                ),
            ));
        }
        self.only(t, "uncertainty.", UNCERTAINTY_KEYS)?;
        let d = Uncertainty::default();
        let s = "uncertainty";
        let sd = |key: &str, limit: &Limit, default: f64| -> Result<f64, ProblemError> {
            Ok(self
                .number(t, s, key, "a standard deviation", limit)?
                .unwrap_or(default))
        };
        // The Icm spread may not exceed the body's own range either.
        let body = g.inertia_max_kg_m2 - g.inertia_min_kg_m2;
        let icm = Limit {
            hi: limits::ICM_SD_KG_M2.hi.min(body),
            ..limits::ICM_SD_KG_M2
        };
        Ok(Uncertainty {
            touchdown_timing_s: sd(
                "touchdown_timing_s",
                &limits::TIMING_SD_S,
                d.touchdown_timing_s,
            )?,
            icm_kg_m2: sd("icm_kg_m2", &icm, d.icm_kg_m2)?,
            angular_momentum_rel: sd(
                "angular_momentum_rel",
                &limits::H_SD_REL,
                d.angular_momentum_rel,
            )?,
            vx0_m_s: sd("vx0_m_s", &limits::VELOCITY_SD_M_S, d.vx0_m_s)?,
            vy0_m_s: sd("vy0_m_s", &limits::VELOCITY_SD_M_S, d.vy0_m_s)?,
        })
    }

    pub(super) fn strategy(&self, t: &Table, g: &Gymnast) -> Result<Strategy, ProblemError> {
        self.only(t, "strategy.", STRATEGY_KEYS)?;
        let (imin, imax) = (g.inertia_min_kg_m2, g.inertia_max_kg_m2);
        let range = self.pair(
            t,
            "strategy.touchdown_icm_range_kg_m2",
            "touchdown_icm_range_kg_m2",
            |lo, hi| lo >= imin && hi <= imax && lo <= hi,
            &format!(
                "[lo, hi] in kg m² with inertia_min_kg_m2 = {} <= lo <= hi <= inertia_max_kg_m2 = {}",
                num(imin),
                num(imax)
            ),
        )?;
        Ok(Strategy {
            touchdown_icm_range_kg_m2: range,
        })
    }

    pub(super) fn model(&self, t: &Table) -> Result<ModelSettings, ProblemError> {
        self.only(t, "model.", MODEL_KEYS)?;
        let d = ModelSettings::default();
        let s = "model";
        let impact_duration_s = self
            .number(
                t,
                s,
                "impact_duration_s",
                "an impact duration",
                &limits::IMPACT_DURATION_S,
            )?
            .unwrap_or(d.impact_duration_s);
        let gravity_m_s2 = self
            .number(
                t,
                s,
                "gravity_m_s2",
                "an acceleration",
                &limits::GRAVITY_M_S2,
            )?
            .unwrap_or(d.gravity_m_s2);
        let rules = "\"capture\" or \"paper\"";
        let balance_rule = match t.get("balance_rule") {
            None => d.balance_rule,
            Some(v @ Value::String(name)) => BalanceRule::parse(name)
                .ok_or_else(|| self.invalid("model.balance_rule", show(v), rules))?,
            Some(v) => return Err(self.invalid("model.balance_rule", show(v), rules)),
        };
        Ok(ModelSettings {
            impact_duration_s,
            gravity_m_s2,
            balance_rule,
        })
    }
}
