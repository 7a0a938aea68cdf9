//! The band's step to the next `ω0` (docs/model.md §4.5): the hidden
//! maxima re-checked, a changed grid re-decided as the full scan decides,
//! and each edge followed; a decision that no longer holds hands the `ω0`
//! to the full scan.

use crate::roots;
use crate::window::scan::{broken, cell_of, half_of, is_candidate, pair, search_half};

use super::edge::{refine, tangent_edge};
use super::*;

impl Tracker {
    /// The maximum `found` on side `half` of candidate `j` as kept
    /// ([`search_half`]'s: −∞ where it is the candidate's own sample), and
    /// the `θ0` of the side's moving end, a jump's sample (NaN for none).
    pub(super) fn hidden(&self, j: usize, half: usize, found: f64) -> (f64, f64) {
        let Some((a, b)) = half_of(j, half, self.layout.thetas.len()) else {
            return (found, f64::NAN);
        };
        if broken(&self.layout.breaks, a) || !(self.moving(a) || self.moving(b)) {
            return (found, f64::NAN);
        }
        let e = if self.moving(a) { a } else { b };
        (found, self.layout.thetas[e])
    }

    /// A bound on `|∂M/∂θ0|` beside sample `e`, from the rates shown there:
    /// [`RATE_SAFETY`] times the largest difference quotient of the
    /// samples within two of `e` (not across a jump).
    fn theta_slope_bound(&self, e: usize) -> f64 {
        let n = self.layout.thetas.len();
        let steepest = (e.saturating_sub(2)..(e + 2).min(n - 1))
            .filter(|&k| !broken(&self.layout.breaks, k))
            .map(|k| {
                (self.values[k + 1] - self.values[k]).abs()
                    / (self.layout.thetas[k + 1] - self.layout.thetas[k])
            })
            .filter(|q| q.is_finite())
            .fold(0.0, f64::max);
        RATE_SAFETY * steepest
    }

    /// The hidden maxima of candidate `k` at or below zero: each stays so
    /// while its drift bound says so; otherwise that half is maximised again
    /// (as the full scan would), and a maximum now above zero is a changed
    /// decision.
    fn recheck_halves(
        &mut self,
        td: &Touchdown,
        k: usize,
        evaluations: &mut u32,
    ) -> Result<(), Changed> {
        let w0 = td.omega0_rad_s;
        let (j, _, _, _) = self.candidates[k];
        for half in 0..2 {
            let (_, found, at, end) = self.candidates[k];
            let m = found[half];
            // A half across a jump, or past an end, is not searched.
            let Some((a, b)) = half_of(j, half, self.layout.thetas.len()) else {
                continue;
            };
            if broken(&self.layout.breaks, a) {
                continue;
            }
            // A half with a jump's sample at an end moved with it: its
            // maximum is bounded with the local rate bounds of its ends, and
            // the part it gained since from that sample's value now, unless
            // the maximum was the candidate's own sample and that is the
            // moving end (evaluated at every ω0, its sign watched: as a
            // fixed half whose maximum is its sample, the band's module docs).
            let (kept, gained) = if self.moving(a) || self.moving(b) {
                let e = if self.moving(a) { a } else { b };
                let grown = (self.layout.thetas[e] - end[half]).abs();
                let rate = self.local[a].max(self.local[b]);
                (
                    m + rate * (w0 - at[half]).abs() < 0.0,
                    (e == j && m == f64::NEG_INFINITY)
                        || self.values[e] + self.theta_slope_bound(e) * grown < 0.0,
                )
            } else {
                (m + self.rate * (w0 - at[half]).abs() < 0.0, true)
            };
            if m > 0.0 || (kept && gained) {
                continue;
            }
            self.refresh(td, j, evaluations)?;
            let (lo, hi) = (self.layout.thetas[a], self.layout.thetas[b]);
            let guess = self.guesses[j];
            let spent = std::cell::Cell::new(0u32);
            let margin = |t: f64| {
                spent.set(spent.get() + 1);
                td.margin(t, guess.is_finite().then_some(guess)).margin_j
            };
            let result = roots::maximise(margin, lo, hi, 1e-10);
            *evaluations += spent.get();
            match result {
                Some((_, fm)) if fm <= 0.0 => {
                    let kept = if fm > self.values[j] {
                        fm
                    } else {
                        f64::NEG_INFINITY
                    };
                    let (kept, end) = self.hidden(j, half, kept);
                    self.candidates[k].1[half] = kept;
                    self.candidates[k].2[half] = w0;
                    self.candidates[k].3[half] = end;
                }
                _ => return Err(Changed),
            }
        }
        Ok(())
    }

    /// The full scan's decisions from the certified grid values at this
    /// `ω0` (the band's module docs): the sampled local maxima (a new one searched as
    /// the full scan does, a kept one with its maxima), and the cell of each
    /// edge, each taken by the one tracked edge of its direction predicted
    /// inside it (`Changed` if none or more than one).
    fn redecide(&mut self, td: &Touchdown, evaluations: &mut u32) -> Result<(), Changed> {
        let mut scratch = std::mem::take(&mut self.scratch);
        let result = self.redecide_with(td, evaluations, &mut scratch);
        self.scratch = scratch;
        result
    }

    /// [`Tracker::redecide`] in the buffers `scratch`.
    fn redecide_with(
        &mut self,
        td: &Touchdown,
        evaluations: &mut u32,
        scratch: &mut Scratch,
    ) -> Result<(), Changed> {
        self.flipped = false;
        let w0 = td.omega0_rad_s;
        let n = self.layout.thetas.len();
        let t = &self.layout.thetas;
        let old = &mut scratch.candidates;
        old.clear();
        std::mem::swap(old, &mut self.candidates);
        let cells = &mut scratch.cells;
        cells.clear();
        for j in 0..n {
            if j + 1 < n && (self.values[j] > 0.0) != (self.values[j + 1] > 0.0) {
                cells.push((t[j], t[j + 1], self.values[j + 1] > 0.0));
            }
            if !is_candidate(&self.values, &self.layout.breaks, j) {
                continue;
            }
            let candidate = match old.iter().find(|o| o.0 == j) {
                Some(&kept) => kept,
                None => {
                    let guess = self.guesses[j];
                    let spent = std::cell::Cell::new(0u32);
                    let margin = |x: f64| {
                        spent.set(spent.get() + 1);
                        td.margin(x, guess.is_finite().then_some(guess)).margin_j
                    };
                    let m0 = self.values[j];
                    let breaks = &self.layout.breaks;
                    let found = [0, 1].map(|half| match half_of(j, half, n) {
                        Some((a, b)) if !broken(breaks, a) => {
                            search_half(&margin, t[a], t[b], m0).0
                        }
                        _ => f64::NEG_INFINITY,
                    });
                    *evaluations += spent.get();
                    let [(f0, e0), (f1, e1)] = [0, 1].map(|half| self.hidden(j, half, found[half]));
                    (j, [f0, f1], [w0; 2], [e0, e1])
                }
            };
            let (c0, c1) = cell_of(j, n);
            for found in candidate.1 {
                if found > 0.0 {
                    cells.push((t[c0], t[c1], true));
                    cells.push((t[c0], t[c1], false));
                }
            }
            self.candidates.push(candidate);
        }
        self.is_candidate.fill(false);
        for &(j, _, _, _) in &self.candidates {
            self.is_candidate[j] = true;
        }
        let predicted = &mut scratch.predicted;
        predicted.clear();
        predicted.extend(self.edges.iter().map(|e| e.predict(w0).0));
        let taken = &mut scratch.taken;
        taken.clear();
        taken.resize(self.edges.len(), false);
        let edges = &mut scratch.edges;
        edges.clear();
        for &(lo, hi, rising) in cells.iter() {
            let mut inside = (0..self.edges.len()).filter(|&i| {
                !taken[i] && self.edges[i].rising == rising && (lo..=hi).contains(&predicted[i])
            });
            let (Some(i), None) = (inside.next(), inside.next()) else {
                return Err(Changed);
            };
            taken[i] = true;
            let mut edge = self.edges[i];
            edge.lo = lo;
            edge.hi = hi;
            edges.push((predicted[i], edge));
        }
        edges.sort_by(|a, b| a.0.total_cmp(&b.0));
        self.edges.clear();
        self.edges.extend(edges.iter().map(|&(_, e)| e));
        Ok(())
    }

    /// The intervals at this `ω0` by continuation, or `Changed` if a
    /// decision of the last full scan may no longer hold.
    pub(super) fn continue_to(
        &mut self,
        td: &Touchdown,
        evaluations: &mut u32,
    ) -> Result<Intervals, Changed> {
        if self.scans < 2 || !self.regular {
            return Err(Changed);
        }
        let w0 = td.omega0_rad_s;
        let n = self.layout.thetas.len();
        let mut rate = self.rate;
        self.fresh.clear();
        self.flipped = false;
        // The jumps (under `paper`): in the same cells as at the last full
        // scan, their samples moved to this `ω0`'s leans and evaluated.
        let jumps = self.layout.thetas.len() > self.grid.len();
        if self.rule_jumps {
            let cells = jump_cells(&self.grid, td);
            if self.layout.cells().ne(cells.iter().map(|c| c.cell)) {
                return Err(Changed);
            }
            if jumps {
                // The cells ending at a sample move with it.
                let edges = &mut self.edges;
                self.layout.move_jumps(&cells, |old, new| {
                    for e in edges.iter_mut() {
                        if e.lo == old {
                            e.lo = new;
                        }
                        if e.hi == old {
                            e.hi = new;
                        }
                    }
                });
                for j in 0..n {
                    if self.moving(j) {
                        self.refresh(td, j, evaluations)?;
                    }
                }
            }
        }
        // Grid signs and comparisons, one point refreshed in turn whatever
        // its margin, every `REFRESH_PERIOD` windows.
        self.since_refresh += 1;
        if self.since_refresh == REFRESH_PERIOD {
            self.since_refresh = 0;
            let c = self.cursor;
            self.refresh(td, c, evaluations)?;
            self.cursor = (c + 1) % n;
        }
        loop {
            self.check_grid(td, rate, evaluations)?;
            rate = self.rate;
            // A grid sign, or the pattern of sampled local maxima at or
            // below zero (which can change only next to a point refreshed
            // at this `ω0`), changed: decide again.
            let moved = self.fresh.iter().any(|&f| {
                (f.saturating_sub(1)..(f + 2).min(n)).any(|j| {
                    is_candidate(&self.values, &self.layout.breaks, j) != self.is_candidate[j]
                })
            });
            if self.flipped || moved {
                self.redecide(td, evaluations)?;
            }
            for k in 0..self.candidates.len() {
                self.recheck_halves(td, k, evaluations)?;
            }
            // A refresh there may have raised the rate bound or flipped a
            // sign: check again.
            if self.rate == rate && !self.flipped {
                break;
            }
        }
        // The edges.
        let tol = BAND_EDGE_TOL_RAD.max(self.settings.edge_tol());
        let mut previous = f64::NEG_INFINITY;
        for e in &mut self.edges {
            let (predicted, slope) = e.predict(w0);
            if !predicted.is_finite() {
                return Err(Changed);
            }
            let mut last = e.root_guess(w0);
            // The first evaluation, with the margin's tangent: where its
            // bound certifies a bracket, that is the edge.
            let x0 = predicted.clamp(e.lo, e.hi);
            *evaluations += 1;
            let (s0, tangent) = td.margin_tangent(x0, last.is_finite().then_some(last));
            if s0.omega_i_rad_s.is_finite() {
                last = s0.omega_i_rad_s;
            }
            let certified = tangent
                .and_then(|t| tangent_edge(x0, s0.margin_j, &t, e.rising, (e.lo, e.hi), tol));
            let (theta, slope) = match certified {
                Some(edge) => edge,
                None => {
                    let mut f = |t: f64| {
                        *evaluations += 1;
                        let s = td.margin(t, last.is_finite().then_some(last));
                        if s.omega_i_rad_s.is_finite() {
                            last = s.omega_i_rad_s;
                        }
                        s.margin_j
                    };
                    let first = (x0, s0.margin_j);
                    refine(&mut f, first, slope, e.rising, (e.lo, e.hi), tol).ok_or(Changed)?
                }
            };
            if theta.is_nan() || theta <= previous {
                return Err(Changed);
            }
            previous = theta;
            if last.is_finite() {
                e.roots.push((w0, last));
            }
            e.record(w0, theta, slope);
        }
        let (lo, hi) = (self.layout.thetas[0], self.layout.thetas[n - 1]);
        let (intervals, regular) = pair(
            self.edges.iter().map(|e| (e.theta(), e.rising)),
            self.values[0] > 0.0,
            lo,
            hi,
        );
        if !regular {
            return Err(Changed);
        }
        Ok(intervals)
    }
}
