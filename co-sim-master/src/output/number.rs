//! How the result CSV prints numbers. A Real is printed in its shortest form that reads back to
//! the same f64, in exactly the text Rust's `{:?}` gives (so result files are byte-identical to
//! those of earlier versions and to what any reader expects): `0.1`, `1.0`, `-0.0`, `1e16`,
//! `1.5e-5`, `5e-324`; non-finite as `nan`, `inf`, `-inf`. zmij finds the digits (a line of 500
//! Reals about 3x faster than with std's Grisu/Dragon: benches/csv.rs); its notation is turned into
//! std's here, and the only numbers where the two may pick different digits (two shortest
//! candidates exactly as near, which zmij rounds to even and std away from zero) go to std itself.

use std::io::Write as _;

/// Appends `x` to `out`. Inlined into the row's loop with its most common case first: a finite
/// plain decimal without a tie (9 % fewer instructions a value than the checks in turn).
#[inline(always)]
pub fn push_real(out: &mut Vec<u8>, x: f64) {
    // Where both write plain decimals (most values of a result file), zmij's text is std's.
    if x.is_finite() && (1e-4..1e15).contains(&x.abs()) && !may_tie(x) {
        out.extend_from_slice(zmij::Buffer::new().format_finite(x).as_bytes());
    } else {
        push_other(out, x);
    }
}

/// Every Real that is not a plain decimal without a tie.
#[inline(never)]
fn push_other(out: &mut Vec<u8>, x: f64) {
    if !x.is_finite() {
        out.extend_from_slice(match (x.is_nan(), x > 0.0) {
            (true, _) => b"nan",
            (false, true) => b"inf",
            (false, false) => b"-inf",
        });
    } else if may_tie(x) {
        // Writing to a Vec cannot fail.
        let _ = write!(out, "{x:?}");
    } else if (1e-4..1e15).contains(&x.abs()) {
        out.extend_from_slice(zmij::Buffer::new().format_finite(x).as_bytes());
    } else {
        push_std_notation(out, zmij::Buffer::new().format_finite(x).as_bytes());
    }
}

/// Appends an Integer (decimal, as std prints it).
pub fn push_integer(out: &mut Vec<u8>, i: i32) {
    out.extend_from_slice(itoa::Buffer::new().format(i).as_bytes());
}

/// zmij writes `1e+16` and `0.00001` where std writes `1e16` and `1e-5` (std's plain notation
/// covers decimal exponents -4..=15, zmij's -5..=15).
fn push_std_notation(out: &mut Vec<u8>, text: &[u8]) {
    if let Some(e) = text.iter().position(|&c| c == b'e') {
        let (mantissa, exponent) = text.split_at(e + 1);
        out.extend_from_slice(mantissa);
        out.extend_from_slice(exponent.strip_prefix(b"+").unwrap_or(exponent));
        return;
    }
    let (sign, body) = match text.strip_prefix(b"-") {
        Some(body) => (&b"-"[..], body),
        None => (&b""[..], text),
    };
    match body.strip_prefix(b"0.0000").and_then(|d| d.split_first()) {
        // 0.0000ddd = d.dd e-5 (zero itself is "0.0").
        Some((first, rest)) => {
            out.extend_from_slice(sign);
            out.push(*first);
            if !rest.is_empty() {
                out.push(b'.');
                out.extend_from_slice(rest);
            }
            out.extend_from_slice(b"e-5");
        }
        None => out.extend_from_slice(text),
    }
}

/// Whether two shortest decimal forms of `x` can be exactly as near to it. That needs the exact
/// decimal value of x to have one digit more than the shortest form (which has at most 17), so
/// 16 to 18 significant digits: a decimal of at most 15 digits is the only short form of its
/// double (f64's 15 safe digits). x = m 2^e with m odd has the exact decimal digits of m 5^-e
/// when e < 0; integers above 2^53 are left to std outright (rare in results).
fn may_tie(x: f64) -> bool {
    let bits = x.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    let fraction = bits & ((1 << 52) - 1);
    let (m, e) = match biased {
        0 => (fraction, -1074),
        _ => (fraction | (1 << 52), biased - 1075),
    };
    if m == 0 {
        return false;
    }
    let zeros = m.trailing_zeros();
    let (m, e) = (m >> zeros, e + zeros as i32);
    if e >= 0 {
        return x.abs() >= 9_007_199_254_740_992.0;
    }
    // 5^26 > 10^18: the exact value has at least 19 digits.
    if e < -25 {
        return false;
    }
    let exact = u128::from(m) * 5u128.pow(e.unsigned_abs());
    (1_000_000_000_000_000..1_000_000_000_000_000_000).contains(&exact)
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    fn text(x: f64) -> String {
        let mut out = Vec::new();
        push_real(&mut out, x);
        String::from_utf8(out).unwrap()
    }

    /// Every case must give std's text, which reads back to the same bits.
    fn check(x: f64) {
        let ours = text(x);
        if x.is_finite() {
            assert_eq!(ours, format!("{x:?}"), "bits {:#x}", x.to_bits());
            assert_eq!(ours.parse::<f64>().unwrap().to_bits(), x.to_bits());
        }
    }

    #[test]
    fn notation_as_std_at_every_boundary() {
        for x in [
            0.0,
            -0.0,
            1.0,
            0.1,
            1e-4,
            9.99e-5,
            1e-5,
            1.5e-5,
            -1.5e-5,
            1e15,
            9.999e15,
            1e16,
            1.5e16,
            -1e-7,
            1e22,
            1e100,
            1.7976931348623157e308,
            5e-324,
            2.2250738585072014e-308,
            1.5,
            0.25,
        ] {
            check(x);
        }
        assert_eq!(text(f64::NAN), "nan");
        assert_eq!(text(f64::INFINITY), "inf");
        assert_eq!(text(f64::NEG_INFINITY), "-inf");
    }

    #[test]
    fn same_text_as_std_for_random_and_tie_prone_values() {
        let mut s: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut next = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            s
        };
        for k in 0..300_000u64 {
            // Any bit pattern; values of every decade; exact quarters near 1e15 (where zmij and
            // std round ties differently); short binary fractions of 16-18 exact digits.
            let r = next();
            check(f64::from_bits(r));
            check((r as f64 / u64::MAX as f64 - 0.5) * 10f64.powi((k % 60) as i32 - 30));
            check((r % (1 << 50)) as f64 + 0.25 * (k % 4) as f64);
            check((r % (1 << 40)) as f64 / f64::from(1u32 << (k % 24)));
        }
    }

    #[test]
    fn integers_as_std() {
        for i in [0, 1, -1, 42, i32::MAX, i32::MIN] {
            let mut out = Vec::new();
            push_integer(&mut out, i);
            assert_eq!(String::from_utf8(out).unwrap(), i.to_string());
        }
    }
}
