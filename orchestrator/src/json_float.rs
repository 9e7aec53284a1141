//! Floats in JSON that read back bit for bit, infinities and NaN included.
//!
//! JSON has no number for ±∞ or NaN: serde_json writes them as `null` and then refuses to read
//! `null` as an `f64`, so a checkpoint holding CMA-ES's initial best (+∞) could never be resumed.
//! Here a finite value stays a JSON number (serde_json's `float_roundtrip` reads it back
//! exactly) and a non-finite one is the string `"inf"`, `"-inf"` or `"nan"`. `null` reads as +∞,
//! the only value older checkpoints wrote it for.
//!
//! Use with `#[serde(with = "crate::json_float")]` on an `f64`, or `json_float::vec` on a
//! `Vec<f64>`.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// An `f64` as JSON: a number when finite, else a string.
#[derive(Debug, Clone, Copy)]
pub struct Float(pub f64);

impl Serialize for Float {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let x = self.0;
        if x.is_finite() {
            s.serialize_f64(x)
        } else if x.is_nan() {
            s.serialize_str("nan")
        } else if x > 0.0 {
            s.serialize_str("inf")
        } else {
            s.serialize_str("-inf")
        }
    }
}

impl<'de> Deserialize<'de> for Float {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Float, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Raw {
            Number(f64),
            Text(String),
            Null(()),
        }
        match Raw::deserialize(d)? {
            Raw::Number(x) => Ok(Float(x)),
            Raw::Null(()) => Ok(Float(f64::INFINITY)),
            Raw::Text(t) => match t.as_str() {
                "inf" => Ok(Float(f64::INFINITY)),
                "-inf" => Ok(Float(f64::NEG_INFINITY)),
                "nan" => Ok(Float(f64::NAN)),
                other => Err(serde::de::Error::custom(format!(
                    "{other:?} is not a number, \"inf\", \"-inf\" or \"nan\""
                ))),
            },
        }
    }
}

pub fn serialize<S: Serializer>(x: &f64, s: S) -> Result<S::Ok, S::Error> {
    Float(*x).serialize(s)
}

pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Float::deserialize(d).map(|f| f.0)
}

/// The same for a `Vec<f64>`.
pub mod vec {
    use super::Float;
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(x: &[f64], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(x.iter().map(|&v| Float(v)))
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
        Ok(Vec::<Float>::deserialize(d)?.into_iter().map(|f| f.0).collect())
    }
}

#[cfg(test)]
mod tests {
    use serde::{Deserialize, Serialize};

    #[derive(Serialize, Deserialize)]
    struct Holder {
        #[serde(with = "super")]
        x: f64,
        #[serde(with = "super::vec")]
        v: Vec<f64>,
    }

    #[test]
    fn every_float_reads_back_bit_for_bit() {
        let values = [f64::INFINITY, f64::NEG_INFINITY, f64::NAN, 0.1, -0.0, 5e-324, f64::MAX];
        for &x in &values {
            let json = serde_json::to_string(&Holder { x, v: values.to_vec() }).unwrap();
            let back: Holder = serde_json::from_str(&json).unwrap();
            assert_eq!(back.x.to_bits(), x.to_bits(), "{json}");
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&back.v), bits(&values), "{json}");
        }
    }

    #[test]
    fn null_is_the_infinity_older_checkpoints_meant_and_junk_is_named() {
        let back: Holder = serde_json::from_str(r#"{"x": null, "v": []}"#).unwrap();
        assert_eq!(back.x, f64::INFINITY);
        let e = serde_json::from_str::<Holder>(r#"{"x": "lots", "v": []}"#)
            .err()
            .unwrap();
        assert!(
            e.to_string().contains("did not match") || e.to_string().contains("lots"),
            "{e}"
        );
    }
}
