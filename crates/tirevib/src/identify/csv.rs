//! Readers of measured data: mobilities (`f_hz,theta_deg,l_m,force,response,re,im`, optional
//! `force_l_m`) and natural frequencies (`n,f_hz`, optional `speed_rad_s`, and for the shell
//! `m`, optional `parity`, `direction`, `kind`). Every error is one line naming the file, the
//! line and the column.

use crate::belt::Component;
use crate::input::{InputError, Named, Num};
use crate::labels::{Direction, Parity};
use crate::numerics::C64;

fn parse_err(origin: &str, message: String) -> InputError {
    InputError::Parse {
        origin: origin.to_string(),
        message,
    }
}

/// A CSV table: header names and records, with the column lookup and cell parsers that name
/// the line and the column in their errors.
struct Table<'a> {
    origin: &'a str,
    headers: Vec<String>,
    records: Vec<(usize, Vec<String>)>,
}

impl<'a> Table<'a> {
    fn read(text: &str, origin: &'a str, needed: &str) -> Result<Self, InputError> {
        let mut rdr = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            .from_reader(text.as_bytes());
        let headers: Vec<String> = rdr
            .headers()
            .map_err(|e| parse_err(origin, e.to_string()))?
            .iter()
            .map(|h| h.to_string())
            .collect();
        let mut records = Vec::new();
        for rec in rdr.records() {
            let rec = rec.map_err(|e| {
                let line = e.position().map(|p| p.line()).unwrap_or(0);
                parse_err(origin, format!("line {line}: {e}"))
            })?;
            let line = rec.position().map(|p| p.line() as usize).unwrap_or(0);
            records.push((line, rec.iter().map(|s| s.to_string()).collect()));
        }
        if records.is_empty() {
            return Err(parse_err(origin, format!("no data rows (need columns {needed})")));
        }
        Ok(Table {
            origin,
            headers,
            records,
        })
    }

    fn col(&self, name: &str, needed: &str) -> Result<usize, InputError> {
        self.opt_col(name)
            .ok_or_else(|| parse_err(self.origin, format!("missing column '{name}' (need columns {needed})")))
    }

    fn opt_col(&self, name: &str) -> Option<usize> {
        self.headers.iter().position(|h| h == name)
    }

    fn cell<'r>(&self, rec: &'r [String], c: usize) -> &'r str {
        rec.get(c).map(String::as_str).unwrap_or("")
    }

    fn number(&self, line: usize, rec: &[String], c: usize) -> Result<f64, InputError> {
        let s = self.cell(rec, c);
        match s.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(parse_err(
                self.origin,
                format!("line {line}: {} = {s:?} is not a finite number", self.headers[c]),
            )),
        }
    }

    fn named<T: Named>(&self, line: usize, rec: &[String], c: usize) -> Result<T, InputError> {
        let s = self.cell(rec, c);
        T::from_name(s).ok_or_else(|| {
            let names: Vec<&str> = T::VARIANTS.iter().map(|(n, _)| *n).collect();
            parse_err(
                self.origin,
                format!(
                    "line {line}: {} = {s:?} is not one of {}",
                    self.headers[c],
                    names.join(", ")
                ),
            )
        })
    }
}

/// One measured mobility value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MobilityPoint {
    /// Line of the file (for messages).
    pub line: usize,
    /// Frequency \[Hz\].
    pub f_hz: f64,
    /// Response angle θ on the tyre, the force acting at θ = 0 \[deg\].
    pub theta_deg: f64,
    /// Axial response position \[m\].
    pub l_m: f64,
    /// Direction of the force.
    pub force: Component,
    /// Axial force position \[m\].
    pub force_l_m: f64,
    /// Direction of the response.
    pub response: Component,
    /// Mobility iω × receptance \[m/s/N\].
    pub y: C64,
}

const MOBILITY_COLUMNS: &str = "f_hz,theta_deg,l_m,force,response,re,im (optional force_l_m)";

/// Read a mobility CSV (rows in any order, directions mixed).
pub fn read_mobility_csv(text: &str, origin: &str) -> Result<Vec<MobilityPoint>, InputError> {
    let t = Table::read(text, origin, MOBILITY_COLUMNS)?;
    let c = |n: &str| t.col(n, MOBILITY_COLUMNS);
    let (cf, ct, cl, cfo, cr, cre, cim) = (
        c("f_hz")?,
        c("theta_deg")?,
        c("l_m")?,
        c("force")?,
        c("response")?,
        c("re")?,
        c("im")?,
    );
    let cfl = t.opt_col("force_l_m");
    let mut out = Vec::with_capacity(t.records.len());
    for (line, rec) in &t.records {
        let line = *line;
        let f_hz = t.number(line, rec, cf)?;
        if f_hz <= 0.0 {
            return Err(parse_err(
                origin,
                format!("line {line}: f_hz = {} must be > 0", Num(f_hz)),
            ));
        }
        let theta_deg = t.number(line, rec, ct)?;
        if !(-1e-9..=360.0 + 1e-9).contains(&theta_deg) {
            return Err(parse_err(
                origin,
                format!(
                    "line {line}: theta_deg = {} is outside [0, 360] degrees",
                    Num(theta_deg)
                ),
            ));
        }
        out.push(MobilityPoint {
            line,
            f_hz,
            theta_deg,
            l_m: t.number(line, rec, cl)?,
            force: t.named(line, rec, cfo)?,
            force_l_m: match cfl {
                Some(k) => t.number(line, rec, k)?,
                None => 0.0,
            },
            response: t.named(line, rec, cr)?,
            y: C64::new(t.number(line, rec, cre)?, t.number(line, rec, cim)?),
        });
    }
    Ok(out)
}

/// One measured natural frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrequencyPoint {
    /// Line of the file (for messages).
    pub line: usize,
    /// Circumferential wave number.
    pub n: u32,
    /// Measured natural frequency \[Hz\].
    pub f_hz: f64,
    /// Ω \[rad/s\] (0 when the column is absent).
    pub speed_rad_s: f64,
    /// Shell: axial index m (parity follows from it).
    pub m: Option<i32>,
    /// Shell/ring at speed: which travelling wave (nearest frequency when absent).
    pub direction: Option<Direction>,
    /// Shell: `bending` (default) or `in-plane` family.
    pub in_plane: bool,
}

/// Read a natural-frequency CSV `n,f_hz[,speed_rad_s]`; with `shell` also `m` (required) and
/// optional `parity` (must agree with m), `direction`, `kind` (`bending`, `in-plane`).
pub fn read_frequency_csv(text: &str, origin: &str, shell: bool) -> Result<Vec<FrequencyPoint>, InputError> {
    let needed = if shell {
        "n,m,f_hz (optional speed_rad_s, parity, direction, kind)"
    } else {
        "n,f_hz (optional speed_rad_s, direction)"
    };
    let t = Table::read(text, origin, needed)?;
    let (cn, cf) = (t.col("n", needed)?, t.col("f_hz", needed)?);
    let cs = t.opt_col("speed_rad_s");
    let cm = if shell { Some(t.col("m", needed)?) } else { None };
    let (cp, cd, ck) = (t.opt_col("parity"), t.opt_col("direction"), t.opt_col("kind"));
    let mut out = Vec::new();
    for (line, rec) in &t.records {
        let line = *line;
        let ns = t.cell(rec, cn);
        let n: u32 = ns.parse().ok().filter(|&n| n <= 10_000).ok_or_else(|| {
            parse_err(
                origin,
                format!("line {line}: n = {ns:?} is not a whole number in [0, 10000]"),
            )
        })?;
        let f_hz = t.number(line, rec, cf)?;
        if f_hz <= 0.0 {
            return Err(parse_err(
                origin,
                format!("line {line}: f_hz = {} must be > 0", Num(f_hz)),
            ));
        }
        let speed_rad_s = match cs {
            Some(k) => t.number(line, rec, k)?,
            None => 0.0,
        };
        let m = match cm {
            Some(k) => {
                let s = t.cell(rec, k);
                let m: i32 =
                    s.parse().ok().filter(|&m| m >= -1).ok_or_else(|| {
                        parse_err(origin, format!("line {line}: m = {s:?} is not a whole number >= -1"))
                    })?;
                if let Some(kp) = cp {
                    let p: Parity = t.named(line, rec, kp)?;
                    if p != Parity::of_axial_index(m) {
                        return Err(parse_err(
                            origin,
                            format!(
                                "line {line}: parity = {p} contradicts m = {m} (odd m is symmetric, even m antisymmetric)"
                            ),
                        ));
                    }
                }
                Some(m)
            }
            None => None,
        };
        let direction = match cd {
            Some(k) if !t.cell(rec, k).is_empty() => Some(t.named::<Direction>(line, rec, k)?),
            _ => None,
        };
        let in_plane = match ck {
            Some(k) => match t.cell(rec, k) {
                "" | "bending" => false,
                "in-plane" => true,
                s => {
                    return Err(parse_err(
                        origin,
                        format!("line {line}: kind = {s:?} is not one of bending, in-plane"),
                    ))
                }
            },
            None => false,
        };
        out.push(FrequencyPoint {
            line,
            n,
            f_hz,
            speed_rad_s,
            m,
            direction,
            in_plane,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mobility_rows_and_errors() {
        let ok = "theta_deg,f_hz,l_m,force,response,re,im\n0,10,0,radial,radial,1e-3,-2e-3\n5,10,0.03,radial,circumferential,0,1\n";
        let p = read_mobility_csv(ok, "m.csv").unwrap();
        assert_eq!(p.len(), 2);
        assert_eq!(p[1].response, Component::Circumferential);
        assert_eq!(p[1].line, 3);
        assert_eq!(p[0].y, C64::new(1e-3, -2e-3));
        let e = read_mobility_csv("f_hz,theta_deg,l_m,response,re,im\n10,0,0,radial,1,0\n", "m.csv")
            .unwrap_err()
            .to_string();
        assert!(e.contains("m.csv") && e.contains("missing column 'force'"), "{e}");
        let e = read_mobility_csv(&ok.replace("1e-3,-2e-3", "NaN,0"), "m.csv")
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 2") && e.contains("re = \"NaN\""), "{e}");
        let e = read_mobility_csv(&ok.replace(",radial,circ", ",vertical,circ"), "m.csv")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("line 3") && e.contains("force = \"vertical\"") && e.contains("axial"),
            "{e}"
        );
        assert!(!e.contains('\n'));
    }

    #[test]
    fn frequency_rows_and_errors() {
        let p = read_frequency_csv("n,f_hz,speed_rad_s\n2,50,0\n3,80.5,10\n", "f.csv", false).unwrap();
        assert_eq!(p[1].speed_rad_s, 10.0);
        let p = read_frequency_csv("n,m,parity,f_hz,kind\n9,0,antisymmetric,455.2,bending\n", "f.csv", true).unwrap();
        assert_eq!(p[0].m, Some(0));
        let e = read_frequency_csv("n,m,parity,f_hz\n9,0,symmetric,455\n", "f.csv", true)
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 2") && e.contains("contradicts m = 0"), "{e}");
        let e = read_frequency_csv("n,f_hz\n9,455\n", "f.csv", true)
            .unwrap_err()
            .to_string();
        assert!(e.contains("missing column 'm'"), "{e}");
        let e = read_frequency_csv("n,f_hz\n2,-4\n", "f.csv", false)
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 2: f_hz = -4 must be > 0"), "{e}");
        let e = read_frequency_csv("n,f_hz\n", "f.csv", false).unwrap_err().to_string();
        assert!(e.contains("no data rows"), "{e}");
    }
}
