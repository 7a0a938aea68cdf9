//! The trajectory of a flight: its state, shape and pose at any time,
//! the sampled trajectory, and the first floor contact of the stick
//! figure, where a flight that is not a landing ends (docs/model.md §11.4).

use serde::Serialize;

use crate::body::{Pose, Shape};

use super::schedule::shape_between;
use super::{smoothstep_rate, Arrival, Flight, Phase, Takeoff};

/// Scan step of [`Flight::floor_contact`] (s): a tenth of the 50 ms or so
/// a point coming down at 5 m/s takes to pass 0.25 m.
pub const FLOOR_SCAN_STEP_S: f64 = 0.005;

/// Where and when a flight that is not a landing first met the floor
/// ([`Flight::floor_contact`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FloorContact {
    /// When (s after take-off).
    pub time_s: f64,
    /// The stick figure's point that touched: `toe`, `heel`, `ankle`,
    /// `knee`, `hip`, `shoulder`, `elbow`, `hand` or `head top`.
    pub point: &'static str,
}
/// The state of the flight at one instant (world frame).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FlightState {
    /// Time after take-off (s).
    pub time_s: f64,
    /// CM `[x, y]` (m).
    pub cm_m: [f64; 2],
    /// Trunk angle `φ` (rad), unwrapped.
    pub trunk_angle_rad: f64,
    /// Trunk angular velocity `φ̇ = (H − A·q̇)/I` (rad/s).
    pub trunk_rate_rad_s: f64,
    /// The shape.
    pub shape: Shape,
    /// Joint rates `[hip, knee, shoulder]` (rad/s).
    pub joint_rates_rad_s: [f64; 3],
    /// `Icm` of the shape (kg m²).
    pub icm_kg_m2: f64,
    /// Ankle joint centre `[x, y]` (m).
    pub ankle_m: [f64; 2],
    /// The phase.
    pub phase: Phase,
}

/// One row of the trajectory CSV: `t, CM x/y, φ, three joint angles, I, φ̇`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TrajectorySample {
    /// Time after take-off (s).
    pub time_s: f64,
    /// CM forward (m).
    pub cm_x_m: f64,
    /// CM height above the floor (m).
    pub cm_y_m: f64,
    /// Trunk angle (rad), unwrapped.
    pub trunk_angle_rad: f64,
    /// Hip flexion (rad).
    pub hip_flexion_rad: f64,
    /// Knee flexion (rad).
    pub knee_flexion_rad: f64,
    /// Shoulder flexion (rad).
    pub shoulder_flexion_rad: f64,
    /// `Icm` (kg m²).
    pub icm_kg_m2: f64,
    /// Trunk angular velocity (rad/s).
    pub trunk_rate_rad_s: f64,
}

impl TrajectorySample {
    /// The CSV header, in field order.
    pub const CSV_HEADER: &'static str = "time_s,cm_x_m,cm_y_m,trunk_angle_rad,hip_flexion_rad,knee_flexion_rad,shoulder_flexion_rad,icm_kg_m2,trunk_rate_rad_s";
}
impl Flight {
    /// The shape and joint rates at `t` (s after take-off).
    pub fn shape_at(&self, open_s: f64, t: f64) -> (Shape, [f64; 3]) {
        let tech = &self.technique;
        let t1 = tech.tuck_duration_s;
        let t3 = open_s + tech.opening_duration_s;
        let rates = |from: &Shape, to: &Shape, sigma: f64, d: f64| -> [f64; 3] {
            if d <= 0.0 {
                return [0.0; 3];
            }
            let a = from.angles_rad();
            let b = to.angles_rad();
            let k = smoothstep_rate(sigma) / d;
            [(b[0] - a[0]) * k, (b[1] - a[1]) * k, (b[2] - a[2]) * k]
        };
        if t < t1 {
            let sigma = t / t1;
            (
                shape_between(&tech.takeoff_shape, &tech.flight_shape, sigma),
                rates(&tech.takeoff_shape, &tech.flight_shape, sigma, t1),
            )
        } else if t < open_s {
            (tech.flight_shape, [0.0; 3])
        } else if t < t3 {
            let sigma = (t - open_s) / tech.opening_duration_s;
            (
                shape_between(&tech.flight_shape, &tech.landing_shape, sigma),
                rates(
                    &tech.flight_shape,
                    &tech.landing_shape,
                    sigma,
                    tech.opening_duration_s,
                ),
            )
        } else {
            (tech.landing_shape, [0.0; 3])
        }
    }

    /// The state at `t` (s after take-off) of the flight of `takeoff` with
    /// the opening at `open_s` (not checked; any `t ≥ 0`).
    pub fn state_at(&self, takeoff: &Takeoff, open_s: f64, t: f64) -> FlightState {
        let c = self.course(takeoff, open_s.max(self.technique.tuck_duration_s));
        let phi = self.phi_at(&c, t);
        let (shape, rates) = self.shape_at(c.t[2], t);
        let e = self.body.evaluate(&shape);
        let a = self.body.momentum_coefficients(&shape);
        let sign = if self.mirrored { -1.0 } else { 1.0 };
        let h_rel = sign * (a[0] * rates[0] + a[1] * rates[1] + a[2] * rates[2]);
        let cm = [c.vx * t, self.cm_y(&c, t)];
        let d = [sign * (e.ankle_m[0] - e.cm_m[0]), e.ankle_m[1] - e.cm_m[1]];
        let (s, co) = phi.sin_cos();
        FlightState {
            time_s: t,
            cm_m: cm,
            trunk_angle_rad: phi,
            trunk_rate_rad_s: (c.h - h_rel) / e.icm_kg_m2,
            shape,
            joint_rates_rad_s: rates,
            icm_kg_m2: e.icm_kg_m2,
            ankle_m: [cm[0] + co * d[0] - s * d[1], cm[1] + s * d[0] + co * d[1]],
            phase: Self::phase(self.piece_at(&c, t)),
        }
    }

    /// When the stick figure first comes down to the floor after take-off,
    /// at or before `before_s`, having been clear of it: the first time its
    /// lowest point ([`Pose::lowest`]: toe, heel, ankle, knee, hip,
    /// shoulder, elbow, hand or head top) reaches `y = 0`, and which point;
    /// `None` if it never comes clear of the floor, or is not down on it
    /// again by `before_s`. For a flight that is not a landing this is
    /// where it ends: a body half a turn short or rotated past the upright
    /// meets the floor with its head, hands or back before the ankle comes
    /// down. The lowest point is scanned every [`FLOOR_SCAN_STEP_S`] and the
    /// first descent refined by Brent's method to 1e-12 s (a dip below the
    /// floor and back within one step is not seen). The points are joint
    /// centres and ends, so the body's surface would touch a little earlier.
    pub fn floor_contact(
        &self,
        takeoff: &Takeoff,
        open_s: f64,
        before_s: f64,
    ) -> Option<FloorContact> {
        if !(before_s.is_finite() && before_s > 0.0) {
            return None;
        }
        let lowest = |t: f64| self.pose_at(takeoff, open_s, t).lowest();
        let height = |t: f64| lowest(t).0;
        let steps = (before_s / FLOOR_SCAN_STEP_S).ceil() as usize;
        let (mut clear, mut prev) = (height(0.0) > 0.0, 0.0);
        for k in 1..=steps {
            let t = (k as f64 * FLOOR_SCAN_STEP_S).min(before_s);
            if height(t) > 0.0 {
                clear = true;
            } else if clear {
                let time_s = crate::roots::brent(height, prev, t, 1e-12).unwrap_or(t);
                return Some(FloorContact {
                    time_s,
                    point: lowest(time_s).1,
                });
            }
            prev = t;
        }
        None
    }

    /// When the flight of `takeoff` opening at `open_s` ends: its
    /// touchdown; for a flight that is not a landing, when the body first
    /// reached the floor ([`Flight::floor_contact`]), else the time of its
    /// non-landing. The trajectory and the stick-figure strip end there.
    pub fn end_s(&self, takeoff: &Takeoff, open_s: f64) -> f64 {
        self.end_of(&self.fly_unchecked(takeoff, open_s), takeoff, open_s)
    }

    /// [`Flight::end_s`] of a flight already flown, `arrival` being its
    /// [`Flight::fly_unchecked`].
    pub fn end_of(&self, arrival: &Arrival, takeoff: &Takeoff, open_s: f64) -> f64 {
        match arrival {
            Arrival::Touchdown(t) => t.time_s,
            Arrival::NoLanding(n) => self
                .floor_contact(takeoff, open_s, n.time_s)
                .map_or(n.time_s, |c| c.time_s),
        }
    }

    /// The trajectory sampled every `step_s` from take-off to `end_s`
    /// (both included; `end_s` typically the touchdown time).
    pub fn trajectory(
        &self,
        takeoff: &Takeoff,
        open_s: f64,
        step_s: f64,
        end_s: f64,
    ) -> Vec<TrajectorySample> {
        let step = if step_s.is_finite() && step_s > 0.0 {
            step_s
        } else {
            0.01
        };
        let end = if end_s.is_finite() {
            end_s.max(0.0)
        } else {
            0.0
        };
        let n = (end / step).floor() as usize;
        let mut times: Vec<f64> = (0..=n).map(|i| i as f64 * step).collect();
        if times.last().is_none_or(|t| end - t > 1e-12) {
            times.push(end);
        }
        times
            .into_iter()
            .map(|t| {
                let s = self.state_at(takeoff, open_s, t);
                TrajectorySample {
                    time_s: t,
                    cm_x_m: s.cm_m[0],
                    cm_y_m: s.cm_m[1],
                    trunk_angle_rad: s.trunk_angle_rad,
                    hip_flexion_rad: s.shape.hip_flexion_rad,
                    knee_flexion_rad: s.shape.knee_flexion_rad,
                    shoulder_flexion_rad: s.shape.shoulder_flexion_rad,
                    icm_kg_m2: s.icm_kg_m2,
                    trunk_rate_rad_s: s.trunk_rate_rad_s,
                }
            })
            .collect()
    }

    /// The stick-figure pose at `t` in the world frame (m).
    pub fn pose_at(&self, takeoff: &Takeoff, open_s: f64, t: f64) -> Pose {
        let s = self.state_at(takeoff, open_s, t);
        let mut p = self.body.pose(&s.shape);
        if self.mirrored {
            for q in [
                &mut p.toe_m,
                &mut p.heel_m,
                &mut p.ankle_m,
                &mut p.knee_m,
                &mut p.hip_m,
                &mut p.shoulder_m,
                &mut p.elbow_m,
                &mut p.hand_m,
                &mut p.head_top_m,
                &mut p.cm_m,
            ] {
                q[0] = -q[0];
            }
        }
        p.placed(p.cm_m, s.trunk_angle_rad, s.cm_m)
    }
}
