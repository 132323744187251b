//! Numbers as text: the shortest text that reads back to the same `f64`, written fast.

/// An `f64` as `{:?}` writes it (the shortest text that reads back to the same number:
/// `0.0001`, `1.0`, `1e-5`, `1.5e16`, `-0.0`, `NaN`, `inf`), from the digits of the faster
/// `ryu` (the same shortest, closest digits, laid out its own way), for the CSV and ISO-MME files.
pub struct Number {
    ryu: ryu::Buffer,
    out: String,
}

impl Number {
    pub fn new() -> Number {
        Number {
            ryu: ryu::Buffer::new(),
            out: String::with_capacity(32),
        }
    }

    /// `x` as `format!("{x:?}")` writes it.
    pub fn debug(&mut self, x: f64) -> &str {
        self.out.clear();
        if !x.is_finite() {
            self.out.push_str(if x.is_nan() {
                "NaN"
            } else if x > 0.0 {
                "inf"
            } else {
                "-inf"
            });
            return &self.out;
        }
        if x == 0.0 {
            self.out
                .push_str(if x.is_sign_negative() { "-0.0" } else { "0.0" });
            return &self.out;
        }
        if may_tie(x) {
            // Its exact value is short: two shortest texts may be equally close, and `ryu`
            // takes the even one where core takes the upper one (96385028347924.625).
            use std::fmt::Write as _;
            let _ = write!(self.out, "{x:?}");
            return &self.out;
        }
        let ax = x.abs();
        if (1e-4..1e16).contains(&ax) {
            // Here ryu writes what {:?} writes (`0.0001`, `12.5`, `1.0`, `-3.25`).
            self.out.push_str(self.ryu.format_finite(x));
            return &self.out;
        }
        if x.is_sign_negative() {
            self.out.push('-');
        }
        // ryu's text: [-]digits[.digits][e[+-]exp]; here the digits d1 d2 ... dn (no
        // leading or trailing zeros) and e with x = 0.d1...dn · 10^e.
        let text = self.ryu.format_finite(x.abs());
        let (mantissa, exp) = match text.find(['e', 'E']) {
            Some(k) => (
                &text[..k],
                text[k + 1..]
                    .parse::<i32>()
                    .expect("ryu writes an integer exponent"),
            ),
            None => (text, 0),
        };
        let mut digits = [0u8; 40];
        let (mut n, mut point) = (0usize, None);
        for b in mantissa.bytes() {
            if b == b'.' {
                point = Some(n);
            } else {
                digits[n] = b;
                n += 1;
            }
        }
        let mut e = point.unwrap_or(n) as i32 + exp;
        let lead = digits[..n].iter().take_while(|&&d| d == b'0').count();
        e -= lead as i32;
        let mut digits = &digits[lead..n];
        while let [rest @ .., b'0'] = digits {
            digits = rest;
        }
        let push = |out: &mut String, d: &[u8]| out.extend(d.iter().map(|&b| b as char));
        if (1e-4..1e16).contains(&ax) {
            if e <= 0 {
                self.out.push_str("0.");
                self.out.extend(std::iter::repeat_n('0', (-e) as usize));
                push(&mut self.out, digits);
            } else if e as usize >= digits.len() {
                push(&mut self.out, digits);
                self.out
                    .extend(std::iter::repeat_n('0', e as usize - digits.len()));
                self.out.push_str(".0");
            } else {
                push(&mut self.out, &digits[..e as usize]);
                self.out.push('.');
                push(&mut self.out, &digits[e as usize..]);
            }
        } else {
            push(&mut self.out, &digits[..1]);
            if digits.len() > 1 {
                self.out.push('.');
                push(&mut self.out, &digits[1..]);
            }
            self.out.push('e');
            self.out.push_str(itoa_i32(e - 1, &mut [0u8; 12]));
        }
        &self.out
    }
}

/// Whether the exact decimal value of `x` (finite, not 0) has at most about 20 significant
/// digits, the only case in which two shortest texts can be equally close to it: `x` = m·2^e
/// with m odd is an integer of up to 2^53 (exactly written, never a tie) or has
/// log10(m·5^-e) + 1 significant digits.
fn may_tie(x: f64) -> bool {
    let bits = x.to_bits();
    let exp_bits = ((bits >> 52) & 0x7ff) as i32;
    let frac = bits & ((1u64 << 52) - 1);
    let (m, e) = if exp_bits == 0 {
        (frac, -1074)
    } else {
        (frac | (1u64 << 52), exp_bits - 1075)
    };
    let tz = m.trailing_zeros() as i32;
    let (m, e) = (m >> tz, e + tz);
    if e >= 0 {
        return x.abs() >= 9007199254740992.0;
    }
    let m_bits = 64 - m.leading_zeros() as i32;
    f64::from(m_bits) * std::f64::consts::LOG10_2 + f64::from(-e) * 5f64.log10() <= 21.0
}

/// `e` in decimal.
fn itoa_i32(e: i32, buf: &mut [u8; 12]) -> &str {
    let mut k = buf.len();
    let mut u = e.unsigned_abs();
    loop {
        k -= 1;
        buf[k] = b'0' + (u % 10) as u8;
        u /= 10;
        if u == 0 {
            break;
        }
    }
    if e < 0 {
        k -= 1;
        buf[k] = b'-';
    }
    std::str::from_utf8(&buf[k..]).expect("ASCII digits")
}

impl Default for Number {
    fn default() -> Number {
        Number::new()
    }
}

#[cfg(test)]
mod number_tests {
    use super::Number;

    #[test]
    fn numbers_are_written_as_debug_writes_them() {
        let mut num = Number::new();
        let mut check = |x: f64| {
            let want = format!("{x:?}");
            assert_eq!(num.debug(x), want, "bits {:#x}", x.to_bits());
        };
        for x in [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.1,
            1e-4,
            9.999999999999999e-5,
            1e-5,
            1.5e-7,
            1e16,
            9999999999999998.0,
            1e15,
            123456.789,
            5e-324,
            f64::MAX,
            f64::MIN_POSITIVE,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            15.277777777777777,
            1.9000000000000001,
            -2.5e-300,
            100.0,
            0.30000000000000004,
            f64::from_bits(0x42d5_ea58_d816_0528), // 96385028347924.625
            0.5,
            0.125,
            1e22,
            2e-3,
        ] {
            check(x);
        }
        // Random bit patterns, and random values of the ranges a run writes.
        let mut s = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            s
        };
        for _ in 0..300_000 {
            check(f64::from_bits(next()));
            let m = (next() >> 11) as f64 / (1u64 << 53) as f64;
            let e = (next() % 40) as i32 - 20;
            check(m * 10f64.powi(e));
            check(-m);
            // Short binary fractions and large integers, where ties live.
            let k = (next() % 60) as i32 - 10;
            check((next() >> (next() % 64)) as f64 * 2f64.powi(-k));
        }
    }
}
