//! `landing`: balanced gymnastics landings after Sheets & Hubbard (2007),
//! "A dynamic approximation of balanced gymnastics landings", Sports
//! Engineering 10, 209–220.
//!
//! Data flows one way: [`problem`] (validated input; a [`body`] gives
//! `Icm` and `r` from segments) → [`impact`] (eqs. 1–3) and [`balance`]
//! (eqs. 4–5), joined in [`model`] → [`window`] (Fig. 4 landing windows) →
//! [`plan`] (robust landing targets) → [`compare`], [`html`] and
//! [`reproduce`] (Figs. 3–9 and the report). [`flight`] flies a body from
//! take-off to touchdown, and [`plan::flight`] plans in the gymnast's own
//! controls (when to open, which landing shape). The frame, the signs and
//! the corrected equations are those of `docs/model.md`.
//!
//! The library writes files only through [`files`] (whole files, by rename)
//! and reads only regular problem files, and
//! depends on no command-line crate: `cargo build --lib
//! --no-default-features` builds it without clap and indicatif, and without
//! depending on anyhow itself (argmin still pulls anyhow in; the `cli`
//! feature, on by default, adds the `landing` binary).

#![warn(missing_docs)]

pub mod balance;
pub mod body;
pub mod charts;
pub mod compare;
pub mod files;
pub mod flight;
pub mod fmt;
pub mod html;
pub mod impact;
pub mod isolate;
pub mod model;
pub mod output;
pub mod plan;
pub mod plot;
pub mod problem;
pub mod report;
pub mod reproduce;
pub mod roots;
pub mod stats;
pub mod window;

pub use balance::BalanceRule;
pub use problem::{Problem, ProblemError};
