//! `vary = "key=v1,v2,…"` of a sweep (`cargo xtask sweep --vary`): parsing a dotted key path
//! into a scenario's TOML document, typing the values after the value already
//! in the file, and the Cartesian product of several `--vary` options.
//!
//! A key path is dot-separated; a segment that is a number indexes an array
//! (`reference.joints.0.offset`). Values are separated by commas outside
//! brackets and quotes, so an array value can be given
//! (`controller.k1=[35,6],[40,8]`). When the key exists in the file its type
//! fixes how a value is read (an integer literal is accepted for a float);
//! when it does not (an optional key left at its default) the value is read as
//! a TOML literal and the scenario's own validation judges the result.

use anyhow::{Context as _, anyhow, bail};

/// One segment of a key path.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Segment {
    /// A table key.
    Key(String),
    /// An array index.
    Index(usize),
}

/// One parsed `--vary` option.
#[derive(Debug, Clone, PartialEq)]
pub struct Vary {
    /// The key path as written (`disturbance.noise_sigma`).
    pub key: String,
    /// Parsed path.
    pub path: Vec<Segment>,
    /// The values, typed.
    pub values: Vec<toml::Value>,
}

/// Splits `s` on commas that are outside `[…]`, `{…}` and quotes.
pub fn split_values(s: &str) -> anyhow::Result<Vec<String>> {
    let (mut out, mut cur, mut depth, mut quote) = (Vec::new(), String::new(), 0i32, None::<char>);
    for c in s.chars() {
        match (quote, c) {
            (Some(q), c) if c == q => {
                quote = None;
                cur.push(c);
            }
            (Some(_), c) => cur.push(c),
            (None, '"' | '\'') => {
                quote = Some(c);
                cur.push(c);
            }
            (None, '[' | '{') => {
                depth += 1;
                cur.push(c);
            }
            (None, ']' | '}') => {
                depth -= 1;
                if depth < 0 {
                    bail!("unbalanced `{c}` in values `{s}`");
                }
                cur.push(c);
            }
            (None, ',') if depth == 0 => out.push(std::mem::take(&mut cur)),
            (None, c) => cur.push(c),
        }
    }
    if quote.is_some() || depth != 0 {
        bail!("unterminated quote or bracket in values `{s}`");
    }
    out.push(cur);
    let out: Vec<String> = out.into_iter().map(|v| v.trim().to_string()).collect();
    if let Some(i) = out.iter().position(String::is_empty) {
        bail!("value {} of `{s}` is empty", i + 1);
    }
    Ok(out)
}

/// Parses a dotted key path.
pub fn parse_path(key: &str) -> anyhow::Result<Vec<Segment>> {
    if key.trim().is_empty() {
        bail!("empty key");
    }
    key.split('.')
        .map(|seg| {
            let seg = seg.trim();
            if seg.is_empty() {
                bail!("key `{key}` has an empty segment");
            }
            Ok(match seg.parse::<usize>() {
                Ok(i) => Segment::Index(i),
                Err(_) => Segment::Key(seg.to_string()),
            })
        })
        .collect()
}

fn describe(v: &toml::Value) -> &'static str {
    match v {
        toml::Value::String(_) => "a string",
        toml::Value::Integer(_) => "an integer",
        toml::Value::Float(_) => "a float",
        toml::Value::Boolean(_) => "a boolean",
        toml::Value::Datetime(_) => "a datetime",
        toml::Value::Array(_) => "an array",
        toml::Value::Table(_) => "a table",
    }
}

/// The value at `path` in `doc`: `Ok(Some)` if present, `Ok(None)` if the
/// last existing container simply lacks the rest (an optional key), an error
/// if the path walks through a non-container or past an array's end.
pub fn lookup<'a>(
    doc: &'a toml::Value,
    key: &str,
    path: &[Segment],
) -> anyhow::Result<Option<&'a toml::Value>> {
    let mut cur = doc;
    for (depth, seg) in path.iter().enumerate() {
        let so_far = || display_path(&path[..depth]);
        cur = match (cur, seg) {
            (toml::Value::Table(t), Segment::Key(k)) => match t.get(k) {
                Some(v) => v,
                None => return Ok(None),
            },
            (toml::Value::Array(a), Segment::Index(i)) => a.get(*i).ok_or_else(|| {
                anyhow!(
                    "key `{key}`: index {i} is out of range, `{}` has {} entries",
                    so_far(),
                    a.len()
                )
            })?,
            (toml::Value::Table(t), Segment::Index(i)) => {
                let keys: Vec<&str> = t.keys().map(String::as_str).collect();
                bail!(
                    "key `{key}`: `{}` is a table (keys: {}), not an array to index with {i}",
                    so_far(),
                    keys.join(", ")
                )
            }
            (other, seg) => bail!(
                "key `{key}`: `{}` is {}, it has no {}",
                so_far(),
                describe(other),
                match seg {
                    Segment::Key(k) => format!("key `{k}`"),
                    Segment::Index(i) => format!("index {i}"),
                }
            ),
        };
    }
    Ok(Some(cur))
}

fn display_path(p: &[Segment]) -> String {
    if p.is_empty() {
        return "(top level)".into();
    }
    p.iter()
        .map(|s| match s {
            Segment::Key(k) => k.clone(),
            Segment::Index(i) => i.to_string(),
        })
        .collect::<Vec<_>>()
        .join(".")
}

/// Reads `s` as a TOML literal (`0.5`, `true`, `"a"`, `[1, 2]`).
fn literal(s: &str) -> Option<toml::Value> {
    let t: toml::Table = toml::from_str(&format!("v = {s}")).ok()?;
    t.get("v").cloned()
}

/// Types `raw` after `existing` (the value in the file), or as a TOML
/// literal when the key is absent.
pub fn typed_value(
    key: &str,
    raw: &str,
    existing: Option<&toml::Value>,
) -> anyhow::Result<toml::Value> {
    let bad =
        |want: &str| anyhow!("key `{key}`: `{raw}` is not {want} (the scenario has {want} there)");
    Ok(match existing {
        Some(toml::Value::Float(_)) => match literal(raw) {
            Some(toml::Value::Float(f)) => toml::Value::Float(f),
            Some(toml::Value::Integer(i)) => toml::Value::Float(i as f64),
            _ => return Err(bad("a float")),
        },
        Some(toml::Value::Integer(_)) => match literal(raw) {
            Some(v @ toml::Value::Integer(_)) => v,
            _ => return Err(bad("an integer")),
        },
        Some(toml::Value::Boolean(_)) => match literal(raw) {
            Some(v @ toml::Value::Boolean(_)) => v,
            _ => return Err(bad("a boolean")),
        },
        Some(toml::Value::String(_)) => match literal(raw) {
            Some(v @ toml::Value::String(_)) => v,
            _ => toml::Value::String(raw.to_string()),
        },
        Some(toml::Value::Array(_)) => match literal(raw) {
            Some(v @ toml::Value::Array(_)) => v,
            _ => return Err(bad("an array")),
        },
        Some(toml::Value::Table(_)) => {
            bail!("key `{key}` names a table; vary one of its keys instead")
        }
        Some(toml::Value::Datetime(_)) => bail!("key `{key}`: datetimes cannot be varied"),
        None => literal(raw).ok_or_else(|| {
            anyhow!("key `{key}`: `{raw}` is not a TOML value (quote strings: '\"text\"')")
        })?,
    })
}

/// Parses one `--vary key=v1,v2,…` against the scenario document.
pub fn parse_vary(spec: &str, doc: &toml::Value) -> anyhow::Result<Vary> {
    let (key, vals) = spec
        .split_once('=')
        .ok_or_else(|| anyhow!("--vary `{spec}`: expected key=v1,v2,…"))?;
    let key = key.trim();
    let path = parse_path(key).with_context(|| format!("--vary `{spec}`"))?;
    let existing = lookup(doc, key, &path)?;
    let raw = split_values(vals).with_context(|| format!("--vary `{spec}`"))?;
    let values = raw
        .iter()
        .map(|r| typed_value(key, r, existing))
        .collect::<anyhow::Result<Vec<_>>>()?;
    Ok(Vary {
        key: key.to_string(),
        path,
        values,
    })
}

/// Writes `value` at `path`, creating missing tables on the way.
pub fn set(
    doc: &mut toml::Value,
    key: &str,
    path: &[Segment],
    value: toml::Value,
) -> anyhow::Result<()> {
    let (last, parents) = path.split_last().ok_or_else(|| anyhow!("empty key"))?;
    let mut cur = doc;
    for seg in parents {
        cur = match (cur, seg) {
            (toml::Value::Table(t), Segment::Key(k)) => t
                .entry(k.clone())
                .or_insert_with(|| toml::Value::Table(toml::Table::new())),
            (toml::Value::Array(a), Segment::Index(i)) => {
                let len = a.len();
                a.get_mut(*i)
                    .ok_or_else(|| anyhow!("key `{key}`: index {i} out of range ({len} entries)"))?
            }
            (other, _) => bail!("key `{key}` walks through {}", describe(other)),
        };
    }
    match (cur, last) {
        (toml::Value::Table(t), Segment::Key(k)) => {
            t.insert(k.clone(), value);
        }
        (toml::Value::Array(a), Segment::Index(i)) => {
            let len = a.len();
            *a.get_mut(*i)
                .ok_or_else(|| anyhow!("key `{key}`: index {i} out of range ({len} entries)"))? =
                value;
        }
        (other, _) => bail!("key `{key}` ends in {}", describe(other)),
    }
    Ok(())
}

/// Every combination of the varied values (first `--vary` slowest); one empty
/// combination when nothing is varied. Entry `k` of a combination indexes
/// `varies[k].values`.
pub fn combinations(varies: &[Vary]) -> Vec<Vec<usize>> {
    let mut out = vec![Vec::new()];
    for v in varies {
        out = out
            .into_iter()
            .flat_map(|c| {
                (0..v.values.len()).map(move |i| {
                    let mut c = c.clone();
                    c.push(i);
                    c
                })
            })
            .collect();
    }
    out
}

/// A value as a short label (`0.5`, `true`, `[1, 2]`, `abc`).
pub fn label(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        toml::Value::Float(f) => format!("{f}"),
        other => other.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn doc() -> toml::Value {
        toml::from_str(
            r#"
            seed = 7
            duration = 30.0
            [robot]
            urdf = "arm.urdf"
            [controller]
            k1 = [35.0, 6.0]
            [disturbance]
            noise_sigma = 0.1
            noise_shared = true
            [[reference.joints]]
            offset = 0.0
            [[reference.joints]]
            offset = 1.0
            "#,
        )
        .unwrap()
    }

    #[test]
    fn parses_floats_and_accepts_integer_literals_for_floats() {
        let v = parse_vary("disturbance.noise_sigma=0,0.05, 0.2", &doc()).unwrap();
        assert_eq!(v.key, "disturbance.noise_sigma");
        assert_eq!(
            v.values,
            vec![
                toml::Value::Float(0.0),
                toml::Value::Float(0.05),
                toml::Value::Float(0.2)
            ]
        );
    }

    #[test]
    fn types_follow_the_file() {
        let d = doc();
        assert_eq!(
            parse_vary("seed=1,2", &d).unwrap().values[1],
            toml::Value::Integer(2)
        );
        assert_eq!(
            parse_vary("disturbance.noise_shared=false", &d)
                .unwrap()
                .values[0],
            toml::Value::Boolean(false)
        );
        assert_eq!(
            parse_vary("robot.urdf=b.urdf", &d).unwrap().values[0],
            toml::Value::String("b.urdf".into())
        );
        let arr = parse_vary("controller.k1=[35,6],[40.5, 8]", &d).unwrap();
        assert_eq!(arr.values.len(), 2);
        assert_eq!(label(&arr.values[1]), "[40.5, 8]");
    }

    #[test]
    fn array_index_paths() {
        let mut d = doc();
        let v = parse_vary("reference.joints.1.offset=0.5,1.5", &d).unwrap();
        assert_eq!(v.path[2], Segment::Index(1));
        set(&mut d, &v.key, &v.path, v.values[1].clone()).unwrap();
        assert_eq!(d["reference"]["joints"][1]["offset"].as_float(), Some(1.5));
        assert_eq!(d["reference"]["joints"][0]["offset"].as_float(), Some(0.0));
    }

    #[test]
    fn bad_values_are_clear_errors() {
        let d = doc();
        let e = parse_vary("disturbance.noise_sigma=0.1,abc", &d)
            .unwrap_err()
            .to_string();
        assert!(e.contains("`abc` is not a float"), "{e}");
        let e = parse_vary("seed=1.5", &d).unwrap_err().to_string();
        assert!(e.contains("not an integer"), "{e}");
        let e = parse_vary("disturbance.noise_shared=yes", &d)
            .unwrap_err()
            .to_string();
        assert!(e.contains("not a boolean"), "{e}");
        let e = format!(
            "{:#}",
            parse_vary("disturbance.noise_sigma=0.1,,0.2", &d).unwrap_err()
        );
        assert!(e.contains("value 2") && e.contains("empty"), "{e}");
        let e = format!("{:#}", parse_vary("controller.k1=[1,2", &d).unwrap_err());
        assert!(e.contains("unterminated"), "{e}");
    }

    #[test]
    fn bad_keys_are_clear_errors() {
        let d = doc();
        let e = parse_vary("noise_sigma", &d).unwrap_err().to_string();
        assert!(e.contains("expected key=v1,v2"), "{e}");
        let e = format!(
            "{:#}",
            parse_vary("disturbance..noise_sigma=1", &d).unwrap_err()
        );
        assert!(e.contains("empty segment"), "{e}");
        let e = parse_vary("duration.x=1", &d).unwrap_err().to_string();
        assert!(e.contains("`duration` is a float"), "{e}");
        let e = parse_vary("reference.joints.5.offset=1", &d)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("index 5 is out of range") && e.contains("2 entries"),
            "{e}"
        );
        let e = parse_vary("disturbance.0=1", &d).unwrap_err().to_string();
        assert!(e.contains("is a table") && e.contains("noise_sigma"), "{e}");
        let e = parse_vary("disturbance=1", &d).unwrap_err().to_string();
        assert!(e.contains("names a table"), "{e}");
        // An absent key is accepted here and judged by the scenario parser.
        let v = parse_vary("disturbance.friction.viscous=0.5", &d).unwrap();
        assert_eq!(v.values[0], toml::Value::Float(0.5));
        let e = parse_vary("disturbance.mystery=not a value", &d)
            .unwrap_err()
            .to_string();
        assert!(e.contains("not a TOML value"), "{e}");
    }

    #[test]
    fn set_creates_missing_tables() {
        let mut d = doc();
        set(
            &mut d,
            "payload.mass",
            &parse_path("payload.mass").unwrap(),
            toml::Value::Float(2.0),
        )
        .unwrap();
        assert_eq!(d["payload"]["mass"].as_float(), Some(2.0));
    }

    #[test]
    fn cartesian_product_order_and_count() {
        let d = doc();
        let a = parse_vary("disturbance.noise_sigma=0,1,2", &d).unwrap();
        let b = parse_vary("seed=5,6", &d).unwrap();
        let c = combinations(&[a, b]);
        assert_eq!(c.len(), 6);
        assert_eq!(c[0], vec![0, 0]);
        assert_eq!(c[1], vec![0, 1]);
        assert_eq!(c[5], vec![2, 1]);
        assert_eq!(combinations(&[]), vec![Vec::<usize>::new()]);
    }

    #[test]
    fn split_respects_quotes_and_brackets() {
        assert_eq!(
            split_values(r#""a,b", [1, 2],3"#).unwrap(),
            vec![r#""a,b""#, "[1, 2]", "3"]
        );
        assert!(split_values("1]").is_err());
    }
}
