//! The intervals of one window, stored without a heap allocation when
//! there are at most two of them ([`INLINE`]).
//!
//! A band is a thousand windows, nearly all of one or two intervals; as a
//! `Vec` each window cost an allocation and a free, about 340 instructions
//! of the band's 7 400 per window (callgrind, issue 7 §4). [`Intervals`]
//! reads as a slice (`Deref<Target = [Interval]>`), iterates and
//! serializes like the `Vec` it replaces (a JSON array), and moves to the
//! heap only from the third interval on.

use std::fmt;
use std::ops::Deref;

use serde::{Serialize, Serializer};

use super::Interval;

/// Intervals kept inline.
pub const INLINE: usize = 2;

/// An unused inline slot (never read: only `..len` is).
const UNUSED: Interval = Interval {
    theta0_min_rad: f64::NAN,
    theta0_max_rad: f64::NAN,
    cut_below: false,
    cut_above: false,
};

/// A window's intervals, in increasing `θ0`: a slice of [`Interval`]s,
/// inline up to two of them.
#[derive(Clone)]
pub struct Intervals {
    /// How many intervals; the first `len` of `inline` hold them while
    /// `len ≤ INLINE`, `spill` holds all of them beyond.
    len: usize,
    inline: [Interval; INLINE],
    spill: Vec<Interval>,
}

impl Intervals {
    /// No intervals (no allocation).
    pub const fn new() -> Self {
        Intervals {
            len: 0,
            inline: [UNUSED; INLINE],
            spill: Vec::new(),
        }
    }

    /// Append `iv` (the caller keeps them in increasing `θ0`).
    pub fn push(&mut self, iv: Interval) {
        if self.len < INLINE {
            self.inline[self.len] = iv;
        } else {
            if self.len == INLINE {
                self.spill.reserve(2 * INLINE);
                self.spill.extend_from_slice(&self.inline);
            }
            self.spill.push(iv);
        }
        self.len += 1;
    }

    /// The intervals as a slice.
    pub fn as_slice(&self) -> &[Interval] {
        if self.len <= INLINE {
            &self.inline[..self.len]
        } else {
            &self.spill
        }
    }

    /// The intervals as a `Vec`.
    pub fn to_vec(&self) -> Vec<Interval> {
        self.as_slice().to_vec()
    }
}

impl Default for Intervals {
    fn default() -> Self {
        Intervals::new()
    }
}

impl Deref for Intervals {
    type Target = [Interval];

    fn deref(&self) -> &[Interval] {
        self.as_slice()
    }
}

impl PartialEq for Intervals {
    fn eq(&self, other: &Self) -> bool {
        self.as_slice() == other.as_slice()
    }
}

impl fmt::Debug for Intervals {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_list().entries(self.as_slice()).finish()
    }
}

impl Serialize for Intervals {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        self.as_slice().serialize(serializer)
    }
}

impl FromIterator<Interval> for Intervals {
    fn from_iter<I: IntoIterator<Item = Interval>>(iter: I) -> Self {
        let mut out = Intervals::new();
        for iv in iter {
            out.push(iv);
        }
        out
    }
}

impl From<Vec<Interval>> for Intervals {
    fn from(v: Vec<Interval>) -> Self {
        if v.len() <= INLINE {
            v.into_iter().collect()
        } else {
            Intervals {
                len: v.len(),
                inline: [UNUSED; INLINE],
                spill: v,
            }
        }
    }
}

impl From<Intervals> for Vec<Interval> {
    fn from(iv: Intervals) -> Self {
        iv.into_iter().collect()
    }
}

impl<'a> IntoIterator for &'a Intervals {
    type Item = &'a Interval;
    type IntoIter = std::slice::Iter<'a, Interval>;

    fn into_iter(self) -> Self::IntoIter {
        self.as_slice().iter()
    }
}

/// The intervals of an [`Intervals`], by value, in order.
pub type IntoIter = std::iter::Chain<
    std::iter::Take<std::array::IntoIter<Interval, INLINE>>,
    std::vec::IntoIter<Interval>,
>;

impl IntoIterator for Intervals {
    type Item = Interval;
    type IntoIter = IntoIter;

    fn into_iter(self) -> IntoIter {
        // Inline or spilled, never both: the other part is empty.
        let inline = if self.len <= INLINE { self.len } else { 0 };
        self.inline.into_iter().take(inline).chain(self.spill)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn iv(k: usize) -> Interval {
        Interval {
            theta0_min_rad: k as f64,
            theta0_max_rad: k as f64 + 0.5,
            cut_below: k == 0,
            cut_above: k == 4,
        }
    }

    /// Every length from 0 to 5 (inline, at the inline capacity, spilled):
    /// built by `push`, `collect` and `From<Vec>`, each reads back as the
    /// `Vec` it was built from, by slice, by value, by reference, as JSON,
    /// in `Debug` and by equality.
    #[test]
    fn reads_as_the_vec_it_was_built_from() {
        for n in 0..=5 {
            let v: Vec<Interval> = (0..n).map(iv).collect();
            let mut pushed = Intervals::new();
            for &x in &v {
                pushed.push(x);
            }
            let collected: Intervals = v.iter().copied().collect();
            let converted = Intervals::from(v.clone());
            for x in [&pushed, &collected, &converted] {
                assert_eq!(x.as_slice(), v.as_slice(), "n = {n}");
                assert_eq!(x.len(), n);
                assert_eq!(x.iter().copied().collect::<Vec<_>>(), v);
                assert_eq!(x.into_iter().copied().collect::<Vec<_>>(), v);
                assert_eq!(x.clone().into_iter().collect::<Vec<_>>(), v);
                assert_eq!(Vec::from(x.clone()), v);
                assert_eq!(x.to_vec(), v);
                assert_eq!(
                    serde_json::to_string(x).expect("serializes"),
                    serde_json::to_string(&v).expect("serializes")
                );
                assert_eq!(format!("{x:?}"), format!("{v:?}"));
                assert_eq!(*x, converted);
            }
            // Unequal to every other length.
            let longer: Intervals = (0..n + 1).map(iv).collect();
            assert_ne!(pushed, longer, "n = {n}");
        }
    }
}
