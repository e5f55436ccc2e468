//! When an archive was packaged, for modelDescription.xml's `generationDateAndTime`: the time of the
//! commit being packaged (or `SOURCE_DATE_EPOCH`, the reproducible-builds convention, when set), so
//! that packaging one commit twice gives the same bytes.

use std::path::Path;
use std::process::Command;

/// Seconds since 1970-01-01T00:00:00Z: `SOURCE_DATE_EPOCH`, else the HEAD commit's committer time,
/// else `None` (a tree without git history: the attribute is left out).
pub fn epoch_seconds(root: &Path) -> Option<i64> {
    if let Some(s) = std::env::var("SOURCE_DATE_EPOCH")
        .ok()
        .and_then(|s| s.trim().parse().ok())
    {
        return Some(s);
    }
    let out = Command::new("git")
        .current_dir(root)
        .args(["log", "-1", "--format=%ct"])
        .output()
        .ok()?;
    if !out.status.success() {
        return None;
    }
    String::from_utf8(out.stdout).ok()?.trim().parse().ok()
}

/// `t` (s since the epoch, UTC) as an xs:dateTime, `YYYY-MM-DDThh:mm:ssZ`.
pub fn xs_date_time(t: i64) -> String {
    let (days, secs) = (t.div_euclid(86_400), t.rem_euclid(86_400));
    let (y, m, d) = civil_from_days(days);
    format!(
        "{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z",
        secs / 3600,
        secs % 3600 / 60,
        secs % 60
    )
}

/// The proleptic Gregorian date of day `z` since 1970-01-01 (H. Hinnant's `civil_from_days`).
fn civil_from_days(z: i64) -> (i64, i64, i64) {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    (y, m, d)
}

#[cfg(test)]
mod tests {
    use super::xs_date_time;

    #[test]
    fn dates_in_xs_form() {
        assert_eq!(xs_date_time(0), "1970-01-01T00:00:00Z");
        assert_eq!(xs_date_time(951_782_400), "2000-02-29T00:00:00Z");
        assert_eq!(xs_date_time(1_797_519_599), "2026-12-17T14:59:59Z");
        assert_eq!(xs_date_time(-1), "1969-12-31T23:59:59Z");
    }
}
