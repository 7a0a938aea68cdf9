//! Reading `[gymnast]`: the mass, the foot, the inertia range and the
//! touchdown line `r(Icm)` given as points, each within its validity
//! range (docs/model.md §5.1).

use toml::{Table, Value};

use super::{as_f64, show, Reader, GYMNAST_KEYS};
use crate::fmt::num;
use crate::problem::bounds::round6_down;
use crate::problem::limits;
use crate::problem::Limit;
use crate::problem::{Gymnast, ProblemError};

impl Reader<'_> {
    pub(super) fn gymnast(&self, t: &Table) -> Result<Gymnast, ProblemError> {
        self.only(t, "gymnast.", GYMNAST_KEYS)?;
        let s = "gymnast";
        let height_m = self.number(t, s, "height_m", "a height", &limits::HEIGHT_M)?;
        let mass_kg = self.required(t, s, "mass_kg", "a mass", &limits::MASS_KG)?;
        let toe_m = self.required(t, s, "toe_m", "a length", &limits::FOOT_M)?;
        let heel_m = self.required(t, s, "heel_m", "a length", &limits::FOOT_M)?;
        // Icm = m k² with the radius of gyration k in its range.
        let k = limits::GYRATION_M;
        let icm = Limit {
            lo: mass_kg * k.lo * k.lo,
            hi: mass_kg * k.hi * k.hi,
            unit: "kg m²",
            ..k
        };
        let what = format!(
            "a moment of inertia mass_kg × k² with radius of gyration k in {}, that is",
            k.describe()
        );
        let imin = self.required(t, s, "inertia_min_kg_m2", &what, &icm)?;
        let imax = self.required(t, s, "inertia_max_kg_m2", &what, &icm)?;
        if imin >= imax {
            return Err(self.invalid(
                "gymnast.inertia_min_kg_m2",
                num(imin),
                &format!("less than gymnast.inertia_max_kg_m2 = {}", num(imax)),
            ));
        }
        // Some |H| must turn at least OMEGA0_MIN at Imax and at most
        // OMEGA0_MAX at Imin (the dismount's bounds).
        let spread = limits::OMEGA0_MAX_RAD_S / limits::OMEGA0_MIN_RAD_S;
        if imax > spread * imin {
            return Err(self.invalid(
                "gymnast.inertia_max_kg_m2",
                num(imax),
                &format!(
                    "at most {} × gymnast.inertia_min_kg_m2 = {} kg m², so that some angular momentum turns \
                     the body at {} to {} rad/s over the inertia range",
                    num(spread),
                    num(round6_down(spread * imin)),
                    num(limits::OMEGA0_MIN_RAD_S),
                    num(limits::OMEGA0_MAX_RAD_S)
                ),
            ));
        }
        let curve = self.radius_curve(t, imin, imax, toe_m, heel_m)?;
        Ok(Gymnast {
            height_m,
            mass_kg,
            toe_m,
            heel_m,
            inertia_min_kg_m2: imin,
            inertia_max_kg_m2: imax,
            radius_curve: curve,
            line: None,
        })
    }

    fn radius_curve(
        &self,
        t: &Table,
        imin: f64,
        imax: f64,
        toe: f64,
        heel: f64,
    ) -> Result<Vec<[f64; 2]>, ProblemError> {
        let key = "gymnast.radius_curve";
        let shape = format!(
            "an array of [Icm kg m², r m] pairs, Icm positive and strictly increasing, r in {}",
            limits::RADIUS_M.describe()
        );
        let arr = match t.get("radius_curve") {
            None => return Err(self.missing(key, &shape)),
            Some(Value::Array(a)) if !a.is_empty() => a,
            Some(v) => return Err(self.invalid(key, show(v), &shape)),
        };
        let mut points: Vec<[f64; 2]> = Vec::with_capacity(arr.len());
        for (k, item) in arr.iter().enumerate() {
            let bad = || self.invalid(&format!("{key}[{k}]"), show(item), &shape);
            let pair = match item {
                Value::Array(p) if p.len() == 2 => p,
                _ => return Err(bad()),
            };
            let (Some(x), Some(r)) = (as_f64(&pair[0]), as_f64(&pair[1])) else {
                return Err(bad());
            };
            if !(x.is_finite() && x > 0.0 && limits::RADIUS_M.contains(r)) {
                return Err(bad());
            }
            if points.last().is_some_and(|p| x <= p[0]) {
                return Err(bad());
            }
            points.push([x, r]);
        }
        let first = points[0][0];
        let last = points[points.len() - 1][0];
        if first > imin || last < imax {
            return Err(self.invalid(
                key,
                show(&t["radius_curve"]),
                &format!(
                    "Icm points covering [inertia_min_kg_m2, inertia_max_kg_m2] = [{}, {}]",
                    num(imin),
                    num(imax)
                ),
            ));
        }
        // r must exceed both foot lengths over the whole range (otherwise the
        // static window asin(dt/r), asin(dh/r) does not exist). A piecewise
        // linear curve attains its minimum at a node or at an end.
        let probe = Gymnast {
            height_m: None,
            mass_kg: 1.0,
            toe_m: toe,
            heel_m: heel,
            inertia_min_kg_m2: imin,
            inertia_max_kg_m2: imax,
            radius_curve: points.clone(),
            line: None,
        };
        let foot = toe.max(heel);
        let candidates = points
            .iter()
            .map(|p| p[0])
            .filter(|x| *x > imin && *x < imax)
            .chain([imin, imax]);
        for icm in candidates {
            let r = probe.radius_m(icm);
            if r <= foot {
                return Err(self.invalid(
                    key,
                    show(&t["radius_curve"]),
                    &format!(
                        "r greater than gymnast.toe_m and gymnast.heel_m (max {}) over the inertia range; r({}) = {}",
                        num(foot),
                        num(icm),
                        num(r)
                    ),
                ));
            }
        }
        Ok(points)
    }
}
