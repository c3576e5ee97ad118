use super::*;

/// A plain CSV of `n` joints at `rate` Hz over `seconds`: q_j = 0.1 j sin(t), its velocity, a
/// torque; with `velocities`, the dq columns too. Row k is line k + 2 (the header is line 1).
fn plain(n: usize, rate: f64, seconds: f64, velocities: bool) -> String {
    let mut header = vec!["t".to_string()];
    header.extend((1..=n).map(|j| format!("q{j}")));
    if velocities {
        header.extend((1..=n).map(|j| format!("dq{j}")));
    }
    header.extend((1..=n).map(|j| format!("tau{j}")));
    let mut text = header.join(",") + "\n";
    let samples = (rate * seconds).round() as usize + 1;
    for k in 0..samples {
        let t = k as f64 / rate;
        let mut row = vec![format!("{t}")];
        row.extend((1..=n).map(|j| format!("{}", 0.1 * j as f64 * t.sin())));
        if velocities {
            row.extend((1..=n).map(|j| format!("{}", 0.1 * j as f64 * t.cos())));
        }
        row.extend((1..=n).map(|j| format!("{}", 5.0 * j as f64 * t.cos())));
        text += &(row.join(",") + "\n");
    }
    text
}

/// `text` with line `line` (from 1) of the file replaced by `f` of it.
fn with_line(text: &str, line: usize, f: impl Fn(&str) -> String) -> String {
    let lines: Vec<String> = (text.lines().enumerate())
        .map(|(k, l)| if k + 1 == line { f(l) } else { l.to_string() })
        .collect();
    lines.join("\n") + "\n"
}

/// `text` with field `field` (from 0) of line `line` set to `value`.
fn with_field(text: &str, line: usize, field: usize, value: &str) -> String {
    with_line(text, line, |l| {
        let mut fields: Vec<&str> = l.split(',').collect();
        fields[field] = value;
        fields.join(",")
    })
}

#[test]
fn a_plain_csv_reads_with_its_joints_rate_and_span() {
    for velocities in [false, true] {
        let log = read(&plain(2, 1000.0, 2.0, velocities)).unwrap();
        let summary = log.summary();
        assert_eq!(summary.format, LogFormat::Csv);
        assert_eq!(summary.joints, ["joint1", "joint2"]);
        assert_eq!(summary.samples, 2001);
        assert!((summary.rate - 1000.0).abs() < 1e-6, "{}", summary.rate);
        assert!((summary.span - 2.0).abs() < 1e-12, "{}", summary.span);
        assert_eq!(summary.velocities, velocities);
        assert_eq!(log.dq.is_some(), velocities);
        // The values are the file's, to the bit (Rust's shortest round-trip formatting).
        let t = 1234.0 / 1000.0;
        assert_eq!(log.q[1][1234], 0.2 * f64::sin(t));
        assert_eq!(log.tau[0][1234], 5.0 * f64::cos(t));
    }
}

#[test]
fn a_ur_rtde_recording_reads_with_ur_s_joint_names() {
    let mut header = vec!["timestamp".to_string()];
    for prefix in [
        "target_q_",
        "actual_q_",
        "actual_qd_",
        "target_moment_",
        "actual_current_",
    ] {
        header.extend((0..6).map(|j| format!("{prefix}{j}")));
    }
    let mut text = header.join(" ") + "\n";
    for k in 0..500 {
        let t = 1000.0 + k as f64 * 0.002;
        let row: Vec<String> = std::iter::once(t)
            .chain((0..30).map(|i| 0.01 * i as f64 * (t - 1000.0)))
            .map(|v| format!("{v}"))
            .collect();
        text += &(row.join(" ") + "\n");
    }
    let log = read(&text).unwrap();
    let summary = log.summary();
    assert_eq!(summary.format, LogFormat::Rtde);
    assert_eq!(summary.joints[0], "shoulder_pan_joint");
    assert_eq!(summary.joints[5], "wrist_3_joint");
    assert_eq!(summary.samples, 500);
    assert!((summary.rate - 500.0).abs() < 1e-6, "{}", summary.rate);
    assert!(summary.velocities);
    assert_eq!(summary.ignored.len(), 12, "{:?}", summary.ignored);
    assert!(summary.ignored.contains(&"target_q_0".to_string()));
    // actual_q_2 is the 3rd of its run: column 1 + 6 + 2, the 8th after the timestamp.
    let t: f64 = 1000.0 + 10.0 * 0.002;
    assert_eq!(log.q[2][10], 0.01 * 8.0 * (t - 1000.0));
}

/// Every kind of bad log is refused with its line and column and what is wrong.
#[test]
fn a_bad_log_is_refused_naming_its_line_and_column() {
    let good = plain(2, 100.0, 1.0, true);
    // Row k is line k + 2; the columns are t, q1, q2, dq1, dq2, tau1, tau2.
    let refused = |text: &str| read(text).unwrap_err().to_string();
    let cases = [
        (
            with_field(&good, 12, 2, "NaN"),
            "line 12: q2: NaN is not a finite number",
        ),
        (
            with_field(&good, 30, 4, "inf"),
            "line 30: dq2: inf is not a finite number",
        ),
        (
            with_field(&good, 7, 1, "abc"),
            "line 7: q1: 'abc' is not a number",
        ),
        (
            with_field(&good, 9, 1, "180"),
            "line 9: q1: 180 is outside [-100, 100] rad: degrees",
        ),
        (
            with_field(&good, 9, 5, "25000"),
            "line 9: tau1: 25000 is outside [-10000, 10000] N m",
        ),
        (
            with_field(&good, 20, 0, "0.165"),
            "line 20: t: time 0.165 comes before the line before's 0.17",
        ),
        (with_field(&good, 20, 0, "0.165"), "not in time order"),
        (
            with_field(&good, 21, 0, "0.18"),
            "line 21: t: time 0.18 repeats the line before's",
        ),
        (
            with_line(&good, 40, |l| {
                l.split(',').take(5).collect::<Vec<_>>().join(",")
            }),
            "line 40: 5 fields, where the header names 7",
        ),
        (
            with_line(&good, 1, |l| l.replace("tau2", "tua2")),
            "line 1: 2 joints' positions and 1 torques (tau1, ...): one each",
        ),
        (
            with_line(&good, 1, |l| l.replace("q2", "q3")),
            "line 1: the column q3 is not in the run from q1 without a break",
        ),
        (
            with_line(&good, 1, |l| l.replace("dq2", "dq1")),
            "line 1: the column dq1 is named twice",
        ),
        (
            with_line(&good, 1, |l| l.replacen("t,", "time,", 1)),
            "line 1: no column t",
        ),
        (
            good.lines().take(6).collect::<Vec<_>>().join("\n"),
            "5 samples; a log needs at least 10",
        ),
    ];
    for (text, expected) in cases {
        let said = refused(&text);
        assert!(
            said.contains(expected),
            "expected {expected:?}, said {said:?}"
        );
    }
    // A gap: rows of one second missing, after t = 0.3 (line 32).
    let lines: Vec<&str> = good.lines().collect();
    let gapped = [&lines[..32], &lines[52..]].concat().join("\n");
    let said = refused(&gapped);
    assert!(
        said.starts_with("line 33: t: a gap of 0.21 s after t = 0.3:"),
        "{said}"
    );
    let factor = format!("more than {GAP_FACTOR} times the median step 0.01 s");
    assert!(said.ends_with(&factor), "{said}");
}

/// No input panics: every prefix of a good log, and bytes of noise, read or are refused.
#[test]
fn no_text_makes_the_reader_panic() {
    let good = plain(3, 50.0, 0.5, false);
    for end in (0..good.len()).step_by(7) {
        let _ = read(&good[..end]);
    }
    for noise in [
        "",
        "\n\n",
        ",,,",
        "t\n1\n2",
        "timestamp actual_q_0\n1 2",
        "\u{feff}t,q1,tau1\n0,0,0",
        "\"t\",\"q1\nx",
    ] {
        let _ = read(noise);
    }
}
