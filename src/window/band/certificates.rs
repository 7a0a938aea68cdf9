//! The band's certificates (docs/model.md §4.5): the rate bounds on
//! `∂M/∂ω0`, and how far in `ω0` each stored grid sign and comparison of
//! neighbours holds (its reach), the points whose reach has expired
//! evaluated again.

use crate::window::scan::broken;

use super::*;

impl Tracker {
    /// Sample `j` is a jump's, whose `θ0` moves with `ω0`.
    pub(super) fn moving(&self, j: usize) -> bool {
        self.layout.grid_of[j].is_none()
    }

    /// Store a fresh grid value, raising the rate bound by what it shows
    /// (not a jump's sample, which moves).
    pub(super) fn observe(&mut self, j: usize, m: f64, w0: f64) {
        let (old, dw) = (self.values[j], (w0 - self.at[j]).abs());
        let mut raised = false;
        if old.is_finite() && m.is_finite() && dw > 0.0 && !self.moving(j) {
            let shown = RATE_SAFETY * (m - old).abs() / dw;
            self.rate = self.rate.max(shown);
            if shown > self.rates[j] {
                self.rates[j] = shown;
                raised = true;
            }
        }
        self.values[j] = m;
        self.at[j] = w0;
        let n = self.layout.thetas.len();
        // A raised bound of `j` raises its neighbours' too, and with them
        // their signs' reaches and the comparisons they take part in. (A
        // raised chunk bound is caught by `check_grid`, which then
        // recomputes every reach.)
        let (signs, pairs) = if raised {
            for k in j.saturating_sub(1)..(j + 2).min(n) {
                self.set_local(k);
            }
            (
                j.saturating_sub(1)..(j + 2).min(n),
                j.saturating_sub(2)..(j + 2).min(n),
            )
        } else {
            (j..j + 1, j.saturating_sub(1)..j + 1)
        };
        for k in signs {
            self.reach_sign[k] = self.sign_reach(k);
        }
        for k in pairs {
            self.reach_pair[k] = self.pair_reach(k);
        }
    }

    /// The bound on `|∂M/∂ω0|` at grid point `j` (the band's module docs): the largest
    /// rate bound of `j` and its two neighbours, and at least the chunk's
    /// bound over [`LOCAL_RATE_SPAN`].
    fn set_local(&mut self, j: usize) {
        let n = self.layout.thetas.len();
        self.local[j] = self.rates[j.saturating_sub(1)..(j + 2).min(n)]
            .iter()
            .fold(self.rate / LOCAL_RATE_SPAN, |a, &b| a.max(b));
    }

    /// Evaluate grid point `j` again; a changed sign is marked in `flipped`,
    /// for the decisions to be made again.
    pub(super) fn refresh(
        &mut self,
        td: &Touchdown,
        j: usize,
        evaluations: &mut u32,
    ) -> Result<(), Changed> {
        let w0 = td.omega0_rad_s;
        if self.at[j] == w0 {
            return Ok(());
        }
        let guess = self.guess(j, w0);
        let s = td.margin(self.layout.thetas[j], guess.is_finite().then_some(guess));
        *evaluations += 1;
        self.fresh.push(j);
        self.store_root(j, s.omega_i_rad_s, w0);
        let was_inside = self.values[j] > 0.0;
        self.observe(j, s.margin_j, w0);
        self.flipped |= (s.margin_j > 0.0) != was_inside;
        Ok(())
    }

    /// The warm start of grid point `j`'s impact solve at `w0`: its last
    /// root moved by its drift (NaN if none).
    pub(super) fn guess(&self, j: usize, w0: f64) -> f64 {
        let moved = self.guesses[j] + self.drifts[j] * (w0 - self.guessed_at[j]);
        if moved.is_finite() {
            moved
        } else {
            self.guesses[j]
        }
    }

    /// Keep grid point `j`'s impact root found at `w0` (if any) and its drift.
    pub(super) fn store_root(&mut self, j: usize, root: f64, w0: f64) {
        if !root.is_finite() {
            return;
        }
        let dw = w0 - self.guessed_at[j];
        self.drifts[j] = if dw != 0.0 {
            (root - self.guesses[j]) / dw
        } else {
            f64::NAN
        };
        self.guesses[j] = root;
        self.guessed_at[j] = w0;
    }

    /// Recompute every local rate bound and every reach (after a full scan,
    /// or when the chunk's rate bound rose).
    pub(super) fn update_all_reaches(&mut self) {
        let n = self.layout.thetas.len();
        for j in 0..n {
            self.set_local(j);
        }
        for j in 0..n {
            self.reach_sign[j] = self.sign_reach(j);
            self.reach_pair[j] = self.pair_reach(j);
        }
    }

    /// After the chunk's rate bound rose: recompute every local rate bound,
    /// and the reaches of the points whose bound changed (a sign's reach
    /// reads its own bound, a comparison's the larger of its two). The
    /// others' reaches are what they were, since their values and bounds
    /// are: the same numbers as [`Tracker::update_all_reaches`].
    fn update_raised_reaches(&mut self) {
        let n = self.layout.thetas.len();
        for j in 0..n {
            let old = self.local[j];
            self.set_local(j);
            if self.local[j] != old {
                self.reach_sign[j] = self.sign_reach(j);
                if j > 0 {
                    self.reach_pair[j - 1] = self.pair_reach(j - 1);
                }
                self.reach_pair[j] = self.pair_reach(j);
            }
        }
    }

    /// The reach of grid point `j`'s sign certificate, `|M_j| / L_j`.
    fn sign_reach(&self, j: usize) -> f64 {
        let v = self.values[j];
        // −∞ (a fall) is re-checked by the turn-by-turn refresh.
        if v.is_finite() {
            stored_reach(v.abs() / self.local[j])
        } else {
            f64::INFINITY
        }
    }

    /// The reach of the comparison of grid points `k` and `k + 1`, where
    /// it decides the local-maximum pattern: a point at or below zero is
    /// compared with its neighbours (an end with its one).
    fn pair_reach(&self, k: usize) -> f64 {
        let n = self.layout.thetas.len();
        if k + 1 >= n || broken(&self.layout.breaks, k) {
            return f64::INFINITY;
        }
        let (a, b) = (self.values[k], self.values[k + 1]);
        if !a.is_finite() || !b.is_finite() || !(a <= 0.0 || b <= 0.0) {
            return f64::INFINITY;
        }
        // Each value moves at most by its own bound, so the larger serves.
        stored_reach((a - b).abs() / self.local[k].max(self.local[k + 1]))
    }

    /// Check every grid certificate at this `ω0`, refreshing each point
    /// whose certificate no longer covers it, until none is left to refresh
    /// and the rate bound is the one the reaches were computed with (`rate`
    /// before any refresh of this `ω0`).
    pub(super) fn check_grid(
        &mut self,
        td: &Touchdown,
        mut rate: f64,
        evaluations: &mut u32,
    ) -> Result<(), Changed> {
        let w0 = td.omega0_rad_s;
        loop {
            if self.rate != rate {
                rate = self.rate;
                self.update_raised_reaches();
            }
            // `dist[j] = |ω0 − ω0'_j|`, with a 0 after the last point (whose
            // comparison on the right has infinite reach).
            for (d, &at) in self.dist.iter_mut().zip(&self.at) {
                *d = (w0 - at).abs();
            }
            let mut from = 0;
            while let Some(k) = self.first_expired(from) {
                let (d0, d1) = (self.dist[k], self.dist[k + 1]);
                if d0 > 0.0 && d0 >= self.reach_sign[k] {
                    self.refresh(td, k, evaluations)?;
                }
                if d0 + d1 > 0.0 && d0 + d1 >= self.reach_pair[k] {
                    self.refresh(td, k, evaluations)?;
                    self.refresh(td, k + 1, evaluations)?;
                    self.dist[k + 1] = 0.0;
                }
                self.dist[k] = 0.0;
                // The comparison on the left of `k` moved with it, and the
                // refresh may have raised the local bounds of `k − 1` (whose
                // comparison on its left then reaches less far too).
                from = k.saturating_sub(2);
            }
            if self.rate == rate {
                return Ok(());
            }
        }
    }

    /// The first grid point from `from` on whose sign, or comparison with
    /// its right neighbour, is no longer covered by its reach at the
    /// distances `dist` (a comparison of two values of this `ω0` is exact).
    ///
    /// This sweeps the whole grid at least once per `ω0`: it tests
    /// [`SCAN_LANES`] points at a time without branches, into a bit mask,
    /// which the compiler turns into vector code, reading past the grid
    /// into the padding (distance 0: never expired).
    fn first_expired(&self, from: usize) -> Option<usize> {
        let n = self.layout.thetas.len();
        let mut start = from;
        while start < n {
            let d = self.dist.get(start..=start + SCAN_LANES)?;
            let signs = self.reach_sign.get(start..start + SCAN_LANES)?;
            let pairs = self.reach_pair.get(start..start + SCAN_LANES)?;
            let mut mask = 0u32;
            for i in 0..SCAN_LANES {
                // `d > 0 && d >= reach`, the reaches being positive
                // (`stored_reach`).
                let expired = (d[i] >= signs[i]) | (d[i] + d[i + 1] >= pairs[i]);
                mask |= u32::from(expired) << i;
            }
            if mask != 0 {
                return Some(start + mask.trailing_zeros() as usize);
            }
            start += SCAN_LANES;
        }
        None
    }
}

/// A reach as stored. One that cannot be told (NaN: a zero margin under a
/// zero rate bound) is none, and a distance of 0 (a value of this `ω0`) is
/// always covered, so none is the least positive `f64`: for a distance
/// `d ≥ 0`, `d >= stored_reach(r)` is then `d > 0 && d >= r` (`r` not NaN),
/// one comparison in [`Tracker::first_expired`] instead of two.
pub(super) fn stored_reach(reach: f64) -> f64 {
    let least = f64::from_bits(1);
    if reach.is_nan() {
        least
    } else {
        reach.max(least)
    }
}
