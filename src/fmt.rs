//! Numbers as text: one formatter for outputs and messages.

/// A float in the shortest form that reads back to the same value, in
/// scientific notation when the decimal form would be longer than 24
/// characters (`1e300`, not 301 digits; `1e-30`, not 32). Every value of
/// ordinary magnitude (1e-5 … 1e7) keeps its decimal form; −0 is `0`.
pub fn num(x: f64) -> String {
    // −0 (a mirrored 0, an empty sum) is 0 to a reader.
    if x == 0.0 {
        return "0".to_string();
    }
    let plain = format!("{x}");
    if plain.len() <= 24 {
        plain
    } else {
        format!("{x:e}")
    }
}

/// A difference with an explicit sign and `decimals` places; one that
/// rounds to zero is `0.00`, never `-0.00` or `+0.00` (a plan that gains
/// −1e-6 points has not lost any a reader can see; `±` would read as an
/// uncertainty).
pub fn signed(x: f64, decimals: usize) -> String {
    let s = format!("{x:+.decimals$}");
    match s.strip_prefix(['+', '-']) {
        Some(digits) if digits.chars().all(|c| c == '0' || c == '.') => digits.to_string(),
        _ => s,
    }
}

/// `n` and the noun, singular for one: `1 problem`, `0 problems`
/// (`plural` is the noun's plural).
pub fn count(n: usize, singular: &str, plural: &str) -> String {
    format!("{n} {}", if n == 1 { singular } else { plural })
}

/// Longest echo of a user's text in a message (characters): a TOML value
/// or key, a line of a measurement file, a file name, a flag's value. The
/// longest messages stay readable; the rest is cut with "…".
pub const ECHO_MAX_CHARS: usize = 80;

/// `s` as a message shows text the user gave: every control character
/// escaped (`\u{0}`), cut to [`ECHO_MAX_CHARS`] characters with "…". The
/// one cap every message uses.
pub fn echo(s: &str) -> String {
    cut(s, ECHO_MAX_CHARS)
}

/// `s` with every control character escaped, cut to `max` characters
/// with "…" ([`echo`] at [`ECHO_MAX_CHARS`]).
pub fn cut(s: &str, max: usize) -> String {
    let mut out = String::new();
    for (k, c) in s.chars().enumerate() {
        if k == max {
            out.push('…');
            break;
        }
        if c.is_control() {
            out.push_str(&format!("\\u{{{:x}}}", c as u32));
        } else {
            out.push(c);
        }
    }
    out
}

/// `s` safe in HTML and SVG text and in quoted attributes (either quote): `&`,
/// `<`, `>`, `"`, `'` as entities, and every control character but tab,
/// newline and carriage return (NUL, escape, DEL, C1…; a parse error in
/// HTML, and NUL would be dropped or replaced) as a visible `\u{…}` escape.
pub fn escape_markup(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            '\t' | '\n' | '\r' => out.push(c),
            c if c.is_control() => out.extend(c.escape_unicode()),
            _ => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::{count, echo, num, signed, ECHO_MAX_CHARS};

    /// Issue 23, item 7: an echo is at most 80 characters and "…", control
    /// characters escaped; a short text is kept whole.
    #[test]
    fn echo_is_capped() {
        let long = "1".repeat(400);
        let shown = echo(&long);
        assert_eq!(shown.chars().count(), ECHO_MAX_CHARS + 1);
        assert!(shown.ends_with('…'));
        assert_eq!(echo("a\nb"), "a\\u{a}b");
        assert_eq!(echo("tuck"), "tuck");
    }

    #[test]
    fn a_difference_that_rounds_to_zero_has_no_sign() {
        assert_eq!(signed(-1e-6, 2), "0.00");
        assert_eq!(signed(0.004, 2), "0.00");
        assert_eq!(signed(-0.0, 2), "0.00");
        assert_eq!(signed(-0.006, 2), "-0.01");
        assert_eq!(signed(12.345, 1), "+12.3");
        assert_eq!(signed(f64::NAN, 2), "NaN");
    }

    #[test]
    fn one_is_singular() {
        assert_eq!(count(1, "problem", "problems"), "1 problem");
        assert_eq!(count(0, "problem", "problems"), "0 problems");
        assert_eq!(count(2, "problem", "problems"), "2 problems");
    }

    #[test]
    fn short_and_exact() {
        assert_eq!(num(0.04), "0.04");
        assert_eq!(num(-0.0), "0");
        assert_eq!(num(0.0), "0");
        assert_eq!(num(-6.51), "-6.51");
        assert_eq!(num(1e300), "1e300");
        assert_eq!(num(1e-30), "1e-30");
        assert_eq!(num(1.5e-9), "0.0000000015");
        assert_eq!(num(f64::INFINITY), "inf");
        // Round trip, long mantissa: 0.1 + 0.2 keeps all 17 digits.
        let x = 0.1 + 0.2;
        assert_eq!(num(x).parse::<f64>().ok(), Some(x));
        let y = 1.234_567_890_123_456_7e-7;
        assert_eq!(num(y).parse::<f64>().ok(), Some(y));
        assert!(num(y).len() <= 24);
    }
}
