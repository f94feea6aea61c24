//! `f64` fields that may be NaN: `metrics.json` writes NaN as `null`
//! (serde_json), and reading back turns `null` into NaN again.

use serde::{Deserialize, Deserializer};

/// `null` → NaN, a number → itself.
///
/// # Errors
/// If the value is neither `null` nor a number.
pub fn de<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}
