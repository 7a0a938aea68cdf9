//! The search for touchdown (docs/model.md §11.4).
//!
//! # CM and touchdown
//!
//! The CM is ballistic: `x = vx t`, `y = y0 + vy t − g t²/2`. The ankle
//! joint centre is at `CM + R(φ)(ankle − CM)_body`; **touchdown** is the first
//! time, in the last half-turn, that it comes down to its standing height
//! above the floor
//! ([`Body::ankle_height_m`](crate::body::Body::ankle_height_m)). "The
//! last half-turn" is defined by the trunk angle: it begins when `φ` first reaches
//! `sign(H)·(2πn − π)` — the trunk head-down for the last time before the
//! `n = somersaults` turns bring it upright (`φ = sign(H)·2πn`). This reads
//! the same for backward (`H > 0`, `φ` growing) and forward (`H < 0`, `φ`
//! falling) somersaults; it excludes the take-off itself, where the ankle
//! starts at the floor. If the ankle is already at or below its standing
//! height when that half-turn begins, the body has hit the floor at least
//! half a turn short ([`NoLandingReason::FloorBeforeLastHalfTurn`]). (Where
//! that moment falls inside a transition it is found by Brent's method on
//! `φ(σ)`, taking `φ` as monotone there, as it is unless the shape change
//! outruns `H`.) The
//! touchdown time is found to 1e-12 s: on a held shape by steps that cannot
//! pass a root (`|f''| ≤ g + r ω²` bounds the ankle height `f` from below
//! by a parabola) ending in Brent's method on a sign change; in a transition
//! on a 32-point grid of `σ` with Brent's method on the first sign change
//! (a dip below the floor and back within one grid step, about 5 ms, is not
//! seen there), unless the CM is too high for the ankle to reach the floor
//! anywhere in the transition (the usual case), which is then skipped.
//!
//! The touchdown lean is `θ0 = φ + ψ_land − sign(H)·2πn`, where `ψ_land` is
//! the landing shape's body-frame angle of the ankle→CM line from the trunk
//! axis: the landing model's `θ0` (CM at `(−r sin θ0, r cos θ0)` from the
//! ankle), counted from the upright of the last turn, not wrapped. A
//! touchdown before the body is rigid in its landing shape, or with
//! `|θ0| > π/2`, is not a landing ([`NoLandingReason`]). The reason is the
//! ankle's; where such a flight first meets the floor with any part of the
//! stick figure (its head, say) is [`Flight::floor_contact`], and its
//! trajectory ends there ([`Flight::end_s`]).

use std::f64::consts::{PI, TAU};

use super::schedule::{Hold, Transition};
use super::{
    Arrival, Flight, FlightError, NoLanding, NoLandingReason, Phase, Takeoff, TouchdownState,
    TOUCHDOWN_TOL_S,
};

/// Grid of `σ` on which a transition is searched for the gate and for a
/// touchdown (sign changes), per transition.
const TRANSITION_GRID: usize = 32;

/// Safe steps allowed on one held shape before giving up (never reached in
/// the tests: a few to a few dozen are used).
const MAX_SAFE_STEPS: usize = 10_000;

/// One flight's schedule and orientation at the piece boundaries.
#[derive(Debug, Clone, Copy)]
pub(super) struct Course {
    pub(super) h: f64,
    pub(super) dir: f64,
    pub(super) vx: f64,
    pub(super) vy: f64,
    pub(super) y0: f64,
    pub(super) n: f64,
    /// Start times of tuck, hold, opening, landing.
    pub(super) t: [f64; 4],
    /// `φ` at those times.
    pub(super) phi: [f64; 4],
}
impl Flight {
    pub(super) fn course(&self, takeoff: &Takeoff, open_s: f64) -> Course {
        let h = takeoff.angular_momentum_kg_m2_s;
        let t1 = self.technique.tuck_duration_s;
        let t2 = open_s;
        let t3 = open_s + self.technique.opening_duration_s;
        let phi0 = takeoff.trunk_angle_rad;
        let phi1 = phi0 + h * self.tuck.totals[0] - self.tuck.totals[1];
        let phi2 = phi1 + h * (t2 - t1) / self.flight_hold.icm_kg_m2;
        let phi3 = phi2 + h * self.opening.totals[0] - self.opening.totals[1];
        Course {
            h,
            dir: h.signum(),
            vx: takeoff.vx_m_s,
            vy: takeoff.vy_m_s,
            y0: takeoff.cm_height_m,
            n: f64::from(takeoff.somersaults),
            t: [0.0, t1, t2, t3],
            phi: [phi0, phi1, phi2, phi3],
        }
    }

    fn transition_of(&self, piece: usize) -> &Transition {
        if piece == 0 {
            &self.tuck
        } else {
            &self.opening
        }
    }

    fn hold_of(&self, piece: usize) -> &Hold {
        if piece == 1 {
            &self.flight_hold
        } else {
            &self.landing_hold
        }
    }

    pub(super) fn cm_y(&self, c: &Course, t: f64) -> f64 {
        c.y0 + c.vy * t - 0.5 * self.gravity_m_s2 * t * t
    }

    /// `φ` at `σ` of transition `piece` (0 or 2).
    fn phi_in_transition(&self, c: &Course, piece: usize, sigma: f64) -> f64 {
        let [p, q, _, _] = self.transition_of(piece).table.all(sigma);
        c.phi[piece] + c.h * p - q
    }

    /// Ankle height above its standing height at `σ` of transition `piece`.
    fn ankle_gap_in_transition(&self, c: &Course, piece: usize, sigma: f64) -> f64 {
        let tr = self.transition_of(piece);
        let [p, q, dx, dy] = tr.table.all(sigma);
        let phi = c.phi[piece] + c.h * p - q;
        let t = c.t[piece] + tr.duration_s * sigma;
        let (s, co) = phi.sin_cos();
        self.cm_y(c, t) + s * dx + co * dy - self.body.ankle_height_m()
    }

    /// Ankle gap and its time derivative on held piece `piece` (1 or 3).
    fn ankle_gap_in_hold(&self, c: &Course, piece: usize, t: f64) -> (f64, f64) {
        let hold = self.hold_of(piece);
        let w = c.h / hold.icm_kg_m2;
        let big_theta = c.phi[piece] + w * (t - c.t[piece]) + hold.psi_rad;
        let (s, co) = big_theta.sin_cos();
        let g = self.gravity_m_s2;
        (
            self.cm_y(c, t) - hold.r_m * co - self.body.ankle_height_m(),
            c.vy - g * t + hold.r_m * w * s,
        )
    }

    fn piece_end(&self, c: &Course, piece: usize) -> f64 {
        if piece == 3 {
            f64::INFINITY
        } else {
            c.t[piece + 1]
        }
    }

    /// Piece containing `t` (the later piece at a boundary, skipping empty
    /// pieces).
    pub(super) fn piece_at(&self, c: &Course, t: f64) -> usize {
        (0..4).rev().find(|&p| t >= c.t[p]).unwrap_or(0)
    }

    pub(super) fn phi_at(&self, c: &Course, t: f64) -> f64 {
        let p = self.piece_at(c, t);
        match p {
            0 | 2 => {
                let d = self.transition_of(p).duration_s;
                let sigma = if d > 0.0 { (t - c.t[p]) / d } else { 1.0 };
                self.phi_in_transition(c, p, sigma)
            }
            _ => c.phi[p] + c.h * (t - c.t[p]) / self.hold_of(p).icm_kg_m2,
        }
    }

    /// The time the last half-turn begins: `φ` first reaches
    /// `sign(H)(2πn − π)`; with the piece it lies in.
    fn gate(&self, c: &Course) -> (f64, usize) {
        let target = c.dir * (TAU * c.n - PI);
        let past = |phi: f64| c.dir * (phi - target) >= 0.0;
        for piece in 0..4 {
            match piece {
                0 | 2 => {
                    let tr = self.transition_of(piece);
                    // φ is taken as monotone across a transition's end
                    // points (it is unless the shape change outruns H).
                    if !past(self.phi_in_transition(c, piece, 1.0)) {
                        continue;
                    }
                    if past(self.phi_in_transition(c, piece, 0.0)) {
                        return (c.t[piece], piece);
                    }
                    // The gate only starts the touchdown search: 1e-10 of
                    // the transition is ample.
                    let f = |s: f64| c.dir * (self.phi_in_transition(c, piece, s) - target);
                    let s = crate::roots::brent(f, 0.0, 1.0, 1e-10).unwrap_or(1.0);
                    return (c.t[piece] + tr.duration_s * s, piece);
                }
                _ => {
                    let end = self.piece_end(c, piece);
                    let w = c.h / self.hold_of(piece).icm_kg_m2;
                    let t = c.t[piece] + (target - c.phi[piece]) / w;
                    if t <= end {
                        return (t.max(c.t[piece]), piece);
                    }
                }
            }
        }
        (c.t[3], 3)
    }

    /// First time in `[from, end)` of held `piece` that the ankle gap comes
    /// down to 0, given it is positive at `from`.
    fn touchdown_in_hold(&self, c: &Course, piece: usize, from: f64) -> Option<f64> {
        let end = self.piece_end(c, piece);
        let hold = self.hold_of(piece);
        let w = c.h / hold.icm_kg_m2;
        let bound = self.gravity_m_s2 + hold.r_m * w * w;
        let gap = |t: f64| self.ankle_gap_in_hold(c, piece, t).0;
        let mut t = from;
        for _ in 0..MAX_SAFE_STEPS {
            let (f, df) = self.ankle_gap_in_hold(c, piece, t);
            if f <= 0.0 {
                return Some(t);
            }
            // Largest step over which f + f'τ − Mτ²/2 stays positive.
            let step = (df + (df * df + 2.0 * bound * f).sqrt()) / bound;
            if df < 0.0 {
                // Near a crossing: try to bracket it just past the Newton step.
                let probe = t + 2.0 * f / -df;
                // f' moves by at most M·τ over τ: with |f'| > 2Mτ it keeps its
                // sign, so f has one root in (t, probe].
                if probe - t < 1e-3
                    && -df > 2.0 * bound * (probe - t)
                    && probe < end
                    && gap(probe) <= 0.0
                {
                    return crate::roots::brent(gap, t, probe, 0.5 * TOUCHDOWN_TOL_S)
                        .or(Some(probe));
                }
            }
            let next = t + step.max(1e-15);
            if next >= end {
                return if gap(end) <= 0.0 {
                    crate::roots::brent(gap, t, end, 0.5 * TOUCHDOWN_TOL_S).or(Some(end))
                } else {
                    None
                };
            }
            t = next;
        }
        None
    }

    /// First `σ ≥ from_sigma` in transition `piece` where the ankle gap comes
    /// down to 0 (grid + Brent), given it is positive at `from_sigma`.
    fn touchdown_in_transition(&self, c: &Course, piece: usize, from_sigma: f64) -> Option<f64> {
        let f = |s: f64| self.ankle_gap_in_transition(c, piece, s);
        let tr = self.transition_of(piece);
        let mut prev = from_sigma;
        let first =
            ((from_sigma * TRANSITION_GRID as f64).floor() as usize + 1).min(TRANSITION_GRID);
        for j in first..=TRANSITION_GRID {
            let sigma = j as f64 / TRANSITION_GRID as f64;
            if f(sigma) <= 0.0 {
                let tol = if tr.duration_s > 0.0 {
                    0.5 * TOUCHDOWN_TOL_S / tr.duration_s
                } else {
                    1e-12
                };
                let s = crate::roots::brent(f, prev, sigma, tol).unwrap_or(sigma);
                return Some(s);
            }
            prev = sigma;
        }
        None
    }

    /// Whether the body is rigid in its landing shape during `piece`.
    fn rigid_landing(&self, piece: usize) -> bool {
        let t = &self.technique;
        match piece {
            3 => true,
            2 => !self.opening.moving,
            1 => !self.opening.moving && t.flight_shape == t.landing_shape,
            _ => !self.opening.moving && !self.tuck.moving && t.takeoff_shape == t.landing_shape,
        }
    }

    pub(super) fn phase(piece: usize) -> Phase {
        [Phase::Tuck, Phase::Hold, Phase::Opening, Phase::Landing][piece.min(3)]
    }

    /// Flies `takeoff` with the opening at `open_s` to touchdown.
    ///
    /// Errors only for invalid input ([`Takeoff::validate`],
    /// [`Flight::check_open_s`]); every valid flight gives an [`Arrival`].
    pub fn fly(&self, takeoff: &Takeoff, open_s: f64) -> Result<Arrival, FlightError> {
        takeoff.validate()?;
        self.check_open_s(open_s)?;
        Ok(self.fly_unchecked(takeoff, open_s))
    }

    /// [`Flight::fly`] without the input checks (the Monte Carlo hot path:
    /// check the nominal input once, keep the samples in range).
    pub fn fly_unchecked(&self, takeoff: &Takeoff, open_s: f64) -> Arrival {
        let c = self.course(takeoff, open_s.max(self.technique.tuck_duration_s));
        let (t_gate, gate_piece) = self.gate(&c);
        let lean_at = |t: f64, piece: usize| self.lean_at(&c, t, piece);
        let no = |reason, time_s: f64, piece: usize| {
            Arrival::NoLanding(NoLanding {
                reason,
                time_s,
                lean_rad: lean_at(time_s, piece),
                phase: Self::phase(piece),
            })
        };
        // Gap at the gate.
        let gap0 = match gate_piece {
            0 | 2 => {
                let d = self.transition_of(gate_piece).duration_s;
                let sigma = if d > 0.0 {
                    (t_gate - c.t[gate_piece]) / d
                } else {
                    1.0
                };
                self.ankle_gap_in_transition(&c, gate_piece, sigma)
            }
            p => self.ankle_gap_in_hold(&c, p, t_gate).0,
        };
        if gap0 <= 0.0 {
            return no(NoLandingReason::FloorBeforeLastHalfTurn, t_gate, gate_piece);
        }
        let mut found = None;
        for piece in gate_piece..4 {
            let start = t_gate.max(c.t[piece]);
            let hit = match piece {
                0 | 2 => {
                    let tr = self.transition_of(piece);
                    if tr.duration_s == 0.0 && !tr.moving {
                        continue;
                    }
                    // The CM parabola is concave: its lowest point over the
                    // transition is at an end. Out of reach of the floor
                    // there, the ankle cannot touch down in it.
                    let low = self
                        .cm_y(&c, start)
                        .min(self.cm_y(&c, c.t[piece] + tr.duration_s));
                    if low - tr.reach_m > self.body.ankle_height_m() {
                        continue;
                    }
                    let from = if piece == gate_piece && tr.duration_s > 0.0 {
                        (t_gate - c.t[piece]) / tr.duration_s
                    } else {
                        0.0
                    };
                    self.touchdown_in_transition(&c, piece, from)
                        .map(|s| c.t[piece] + tr.duration_s * s)
                }
                _ => {
                    if self.piece_end(&c, piece) <= start {
                        continue;
                    }
                    self.touchdown_in_hold(&c, piece, start)
                }
            };
            if let Some(t) = hit {
                found = Some((t, piece));
                break;
            }
        }
        let Some((t, piece)) = found else {
            return no(NoLandingReason::NoTouchdown, t_gate, gate_piece);
        };
        if !self.rigid_landing(piece) {
            let reason = if piece == 2 {
                NoLandingReason::StillOpening
            } else {
                NoLandingReason::BeforeOpening
            };
            return no(reason, t, piece);
        }
        let hold = &self.landing_hold;
        let phi = self.phi_at_piece(&c, t, piece);
        let theta0 = phi + hold.psi_rad - c.dir * TAU * c.n;
        if theta0.abs() > 0.5 * PI {
            let reason = if c.dir * theta0 < 0.0 {
                NoLandingReason::UnderRotated
            } else {
                NoLandingReason::OverRotated
            };
            return no(reason, t, piece);
        }
        Arrival::Touchdown(TouchdownState {
            time_s: t,
            theta0_rad: theta0,
            omega0_rad_s: c.h / hold.icm_kg_m2,
            icm_kg_m2: hold.icm_kg_m2,
            r_m: hold.r_m,
            vx0_m_s: c.vx,
            vy0_m_s: c.vy - self.gravity_m_s2 * t,
            rotation_rad: phi - c.phi[0],
            cm_m: [c.vx * t, self.cm_y(&c, t)],
        })
    }

    /// `φ` at `t`, known to lie in `piece` (boundaries belong to either).
    fn phi_at_piece(&self, c: &Course, t: f64, piece: usize) -> f64 {
        match piece {
            0 | 2 => {
                let d = self.transition_of(piece).duration_s;
                let sigma = if d > 0.0 { (t - c.t[piece]) / d } else { 1.0 };
                self.phi_in_transition(c, piece, sigma)
            }
            p => c.phi[p] + c.h * (t - c.t[p]) / self.hold_of(p).icm_kg_m2,
        }
    }

    /// Ankle→CM lean at `t` in `piece`, from the upright of the last turn.
    fn lean_at(&self, c: &Course, t: f64, piece: usize) -> f64 {
        let d = match piece {
            0 | 2 => {
                let tr = self.transition_of(piece);
                let sigma = if tr.duration_s > 0.0 {
                    (t - c.t[piece]) / tr.duration_s
                } else {
                    1.0
                };
                [tr.table.at(2, sigma), tr.table.at(3, sigma)]
            }
            p => self.hold_of(p).ankle_from_cm_m,
        };
        self.phi_at_piece(c, t, piece) + d[0].atan2(-d[1]) - c.dir * TAU * c.n
    }
}
