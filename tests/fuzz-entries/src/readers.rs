//! The text readers: modelDescription.xml, SSP (.ssd and .ssv), the input CSV. Bytes that are not
//! UTF-8 are read lossily, as a file read would refuse them before the parser sees them.

use std::path::Path;

/// modelDescription.xml: read, validated, written back (whatever was read must be writable).
pub fn model_description(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    if let Ok(md) = model_description::from_str(&text) {
        let _ = model_description::validate(&md);
        let _ = model_description::to_string(&md);
    }
}

/// The same bytes as an SSD and as an SSV file. Files the SSD names resolve against a directory
/// that does not exist, so nothing outside the input is read.
pub fn ssp(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    let at = Path::new("/nonexistent/acts-fuzz/System.ssd");
    let _ = co_sim_master::ssp::parse_ssd(&text, at);
    let _ = co_sim_master::ssp::parse_ssv(&text, &at.with_extension("ssv"));
}

/// The input CSV of `cosim run --input`: read, then every column sampled at a few times, held and
/// interpolated. A table that was read has a value for each of its columns at any time.
pub fn input_csv(data: &[u8]) -> Result<(), String> {
    let text = String::from_utf8_lossy(data);
    let Ok(table) = co_sim_master::input::InputTable::parse(&text, "fuzz.csv") else {
        return Ok(());
    };
    if table.columns.len() != table.names.len()
        || table.columns.iter().any(|c| c.len() != table.times.len())
    {
        return Err(format!(
            "a table of {} names, {} times and columns of {:?} rows",
            table.names.len(),
            table.times.len(),
            table.columns.iter().map(Vec::len).collect::<Vec<_>>()
        ));
    }
    for j in 0..table.names.len() {
        for t in [f64::NEG_INFINITY, -1.0, 0.0, 0.5, 1.0, 1e300, f64::NAN] {
            for hold in [true, false] {
                if table.value(j, t, hold).is_none() {
                    return Err(format!("column {j} has no value at t = {t} (hold {hold})"));
                }
            }
        }
    }
    Ok(())
}
