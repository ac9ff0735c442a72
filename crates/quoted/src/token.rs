//! A number as a results doc writes it: `6.071e4`, `−3.4`, `1,152`, `0.015`, and lists of them
//! joined by ` / `.

use std::ops::Range;

/// One quoted number: its text, where it is, its value and how it is written.
#[derive(Debug, Clone, PartialEq)]
pub struct Quoted {
    /// The number as written.
    pub text: String,
    /// Its byte range in the text after the marker.
    pub span: Range<usize>,
    /// Its value.
    pub value: f64,
    /// Digits after the decimal point (of the mantissa, in e-notation).
    decimals: usize,
    /// The exponent of e-notation, if written so.
    exponent: Option<i32>,
    /// Written with thousands separators (`1,152`).
    thousands: bool,
    /// Written with the typographic minus `−` rather than `-`.
    typographic_minus: bool,
    /// Written with an explicit `+` when positive.
    plus: bool,
}

impl Quoted {
    /// Half a unit in the last written digit: how far a value may be and still be written so.
    pub fn half_unit(&self) -> f64 {
        0.5 * 10f64.powi(self.exponent.unwrap_or(0) - self.decimals as i32)
    }

    /// Whether `v` rounds to this number at its written precision (with 1e-9 of slack for the
    /// binary representation of a value that sits on the rounding boundary).
    pub fn holds(&self, v: f64) -> bool {
        (v - self.value).abs() <= self.half_unit() * (1.0 + 1e-9)
    }
}

/// `v` written as `like` is: the same notation, digits, separators and minus sign.
pub fn format_like(like: &Quoted, v: f64) -> String {
    let body = match like.exponent {
        Some(_) => format!("{:.*e}", like.decimals, v.abs()),
        None => {
            let plain = format!("{:.*}", like.decimals, v.abs());
            if like.thousands {
                group_thousands(&plain)
            } else {
                plain
            }
        }
    };
    let zero = body.chars().all(|c| matches!(c, '0' | '.' | ',' | 'e'));
    let sign = match (v < 0.0 && !zero, like.typographic_minus) {
        (false, _) if like.plus && !zero => "+",
        (false, _) => "",
        (true, true) => "−",
        (true, false) => "-",
    };
    format!("{sign}{body}")
}

/// `1234567.5` → `1,234,567.5`.
fn group_thousands(plain: &str) -> String {
    let (int, frac) = plain.split_at(plain.find('.').unwrap_or(plain.len()));
    let mut out = String::new();
    for (i, c) in int.chars().enumerate() {
        if i > 0 && (int.len() - i) % 3 == 0 {
            out.push(',');
        }
        out.push(c);
    }
    out + frac
}

/// The numbers at the start of `s`: one, or several joined by ` / `.
pub fn parse_list(s: &str) -> Option<Vec<Quoted>> {
    let mut out = vec![parse(s, 0)?];
    loop {
        let end = out.last().expect("one").span.end;
        let rest = &s[end..];
        let trimmed = rest.trim_start_matches(' ');
        let Some(after) = trimmed.strip_prefix('/') else {
            break;
        };
        let gap = after.len() - after.trim_start_matches(' ').len();
        let at = end + (rest.len() - trimmed.len()) + 1 + gap;
        match parse(s, at) {
            Some(q) => out.push(q),
            None => break,
        }
    }
    Some(out)
}

/// The number starting at byte `at` of `s`.
fn parse(s: &str, at: usize) -> Option<Quoted> {
    let b = &s[at..];
    let (typographic_minus, negative, plus, mut i) = if b.starts_with('−') {
        (true, true, false, '−'.len_utf8())
    } else if b.starts_with('-') {
        (false, true, false, 1)
    } else if b.starts_with('+') {
        (false, false, true, 1)
    } else {
        (false, false, false, 0)
    };
    let bytes = b.as_bytes();
    let digit = |j: usize| bytes.get(j).is_some_and(u8::is_ascii_digit);
    let mut digits = String::new();
    let mut thousands = false;
    while digit(i) {
        digits.push(bytes[i] as char);
        i += 1;
        // a thousands separator is a comma followed by exactly three digits
        if bytes.get(i) == Some(&b',') && (1..=3).all(|k| digit(i + k)) && !digit(i + 4) {
            thousands = true;
            i += 1;
        }
    }
    if digits.is_empty() {
        return None;
    }
    let mut decimals = 0;
    if bytes.get(i) == Some(&b'.') && digit(i + 1) {
        digits.push('.');
        i += 1;
        while digit(i) {
            digits.push(bytes[i] as char);
            decimals += 1;
            i += 1;
        }
    }
    let mut exponent = None;
    if bytes.get(i) == Some(&b'e') {
        let mut j = i + 1;
        let neg = bytes.get(j) == Some(&b'-');
        if neg || bytes.get(j) == Some(&b'+') {
            j += 1;
        }
        let from = j;
        while digit(j) {
            j += 1;
        }
        if j > from {
            let e: i32 = b[from..j].parse().ok()?;
            exponent = Some(if neg { -e } else { e });
            i = j;
        }
    }
    let mantissa: f64 = digits.parse().ok()?;
    let value = mantissa * 10f64.powi(exponent.unwrap_or(0));
    let value = if negative { -value } else { value };
    Some(Quoted {
        text: b[..i].to_string(),
        span: at..at + i,
        value,
        decimals,
        exponent,
        thousands,
        typographic_minus,
        plus,
    })
}

#[cfg(test)]
mod tests {
    use super::{format_like, parse_list};

    #[test]
    fn reads_the_notations_of_the_docs() {
        let q = &parse_list("6.071e4 (spread)").unwrap()[0];
        assert_eq!((q.value, q.text.as_str()), (60_710.0, "6.071e4"));
        assert!((q.half_unit() - 5.0).abs() < 1e-12);
        let q = &parse_list("−3.4 %").unwrap()[0];
        assert_eq!((q.value, q.half_unit()), (-3.4, 0.05));
        let q = &parse_list("4,129,680 N").unwrap()[0];
        assert_eq!((q.value, q.half_unit()), (4_129_680.0, 0.5));
        let q = &parse_list("1,15 and").unwrap()[0];
        assert_eq!(
            q.text, "1",
            "a comma not before three digits ends the number"
        );
        let q = &parse_list("2.2e-7 of").unwrap()[0];
        assert!((q.value - 2.2e-7).abs() < 1e-20 && q.text == "2.2e-7");
        let l = parse_list("0.9 / 2.5 / 14.6 %, then / 3").unwrap();
        let v: Vec<f64> = l.iter().map(|q| q.value).collect();
        assert_eq!(v, [0.9, 2.5, 14.6]);
        assert!(parse_list("x 3").is_none());
    }

    #[test]
    fn writes_like_the_quote() {
        let q = &parse_list("−3.4").unwrap()[0];
        assert_eq!(format_like(q, -0.04), "0.0");
        assert_eq!(format_like(q, -12.34), "−12.3");
        assert_eq!(format_like(q, 1.26), "1.3");
        let q = &parse_list("+1.2 %").unwrap()[0];
        assert_eq!((q.value, format_like(q, 0.96)), (1.2, "+1.0".to_string()));
        let q = &parse_list("9.9e9").unwrap()[0];
        assert_eq!(format_like(q, 9.96e9), "1.0e10");
    }
}
