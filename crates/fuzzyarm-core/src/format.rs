//! Numbers as text for errors, labels and tables. Its own file, so that the configuration and
//! its checks, which both print numbers, need not import each other.

/// A number as short text that reads back as the same value to 12 significant digits: `1e300`,
/// not 301 digits; `30`, not `30.000000000000004`; `0.03`, `2000000`, `1e-7`.
pub fn short_number(value: f64) -> String {
    short_number_to(value, 12)
}

/// `value` rounded to `digits` significant digits (at least 1), as short as
/// [`short_number`]: plain from 1e-4 up to 1e7, scientific outside (`707.1`, `0.1139`, `1e-7`).
pub fn short_number_to(value: f64, digits: usize) -> String {
    if !value.is_finite() {
        return format!("{value}");
    }
    let rounded: f64 = format!("{value:.*e}", digits.max(1) - 1)
        .parse()
        .unwrap_or(value);
    let magnitude = rounded.abs();
    if magnitude != 0.0 && !(1e-4..1e7).contains(&magnitude) {
        format!("{rounded:e}")
    } else {
        format!("{rounded}")
    }
}

/// `value` rounded to `digits` significant digits (at least 1) for reading, trailing zeros
/// dropped: plain from 1e-2 up to 1e6 (`0.029`, `830.5`, `12`), scientific outside (`2.9e-5`).
pub fn significant(value: f64, digits: usize) -> String {
    let trim = |text: &str| {
        if text.contains('.') {
            text.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            text.to_string()
        }
    };
    if value == 0.0 || !value.is_finite() {
        return format!("{value}");
    }
    let digits = digits.max(1);
    let exponent = value.abs().log10().floor() as i32;
    if !(-2..6).contains(&exponent) {
        let text = format!("{value:.*e}", digits - 1);
        let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
        return format!("{}e{exponent}", trim(mantissa));
    }
    let decimals = (digits as i32 - 1 - exponent).max(0) as usize;
    trim(&format!("{value:.decimals$}"))
}

/// An estimate and its standard error as text, `7.49 ± 0.016`: the value to 4 significant
/// digits, the error to 2.
pub fn with_error(value: f64, error: f64) -> String {
    format!("{} ± {}", significant(value, 4), significant(error, 2))
}

/// Per-joint values as text, `1.23e-2 / 4.56e-3`, with `digits` after the point.
pub fn per_joint_text(values: &[f64], digits: usize) -> String {
    values
        .iter()
        .map(|v| format!("{v:.digits$e}"))
        .collect::<Vec<_>>()
        .join(" / ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_short_number_reads_back_as_the_same_value() {
        for value in [30.0, 0.03, 2e6, 1e-7, 1e300, -4.5, 0.1 + 0.2, 123456.789] {
            let text = short_number(value);
            let read: f64 = text.parse().unwrap();
            assert!(
                (read - value).abs() <= 1e-11 * value.abs(),
                "{value}: {text}"
            );
            assert!(text.len() <= 14, "{value}: {text} is not short");
        }
        assert_eq!(short_number(30.000000000000004), "30");
        assert_eq!(short_number(1e300), "1e300");
        assert_eq!(short_number(f64::INFINITY), "inf");
    }

    #[test]
    fn a_number_to_four_digits_is_short_and_keeps_short_values() {
        assert_eq!(short_number_to(707.106781176, 4), "707.1");
        assert_eq!(short_number_to(0.113949366139, 4), "0.1139");
        assert_eq!(short_number_to(1e5, 4), "100000");
        assert_eq!(short_number_to(0.0025, 4), "0.0025");
        assert_eq!(short_number_to(2.5e-7, 4), "2.5e-7");
        assert_eq!(short_number_to(-12.34567, 4), "-12.35");
        assert_eq!(short_number_to(f64::NAN, 4), "NaN");
    }

    #[test]
    fn significant_digits_round_and_drop_trailing_zeros() {
        assert_eq!(significant(0.0290001, 4), "0.029");
        assert_eq!(significant(830.54, 4), "830.5");
        assert_eq!(significant(12.0, 4), "12");
        assert_eq!(significant(2.9e-5, 3), "2.9e-5");
        assert_eq!(significant(1.234e7, 2), "1.2e7");
        assert_eq!(significant(0.0, 3), "0");
        assert_eq!(
            per_joint_text(&[1.234e-2, 4.567e-3], 2),
            "1.23e-2 / 4.57e-3"
        );
    }
}
