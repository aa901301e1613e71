//! The encoding of results for the JS boundary: any `Serialize` value as a
//! flat tape that `www/js/tape.js` turns into plain JS values in one call.
//!
//! Building the objects from Rust costs a call into JS for every field and
//! number (serde-wasm-bindgen); the tape is written here with no JS call and
//! read there in a loop. The JS values are those of serde-wasm-bindgen's
//! `Serializer::json_compatible()`:
//! - structs and maps are plain objects (map keys must be strings), in
//!   field order; sequences, tuples and tuple structs are arrays;
//! - numbers are JS numbers, NaN and infinities included; 64-bit integers
//!   beyond 2^53 are an error; `None` and `()` are `null`;
//! - enum variants: unit `"Name"`, the others `{ "Name": value }`;
//! - bytes are arrays of numbers.
//!
//! The tape: `ops` (u32), `nums` (f64, in the order the ops take them) and a
//! string table (`text` with the UTF-16 `spans` of its strings: start,
//! length). A value is one of the `op` codes below; an object is `OBJECT`,
//! then (string index, value) pairs, then [`END`]; an array is `ARRAY`, its
//! values, then [`END`].

use std::collections::HashMap;
use std::fmt;
use std::hash::{BuildHasherDefault, Hasher};

use serde::ser::{self, Serialize};

use crate::Error;

/// The op codes (`www/js/tape.js` has the same).
pub mod op {
    pub const NULL: u32 = 0;
    pub const TRUE: u32 = 1;
    pub const FALSE: u32 = 2;
    /// The next number of `nums`.
    pub const NUMBER: u32 = 3;
    /// Followed by a string index.
    pub const STRING: u32 = 4;
    pub const ARRAY: u32 = 5;
    pub const OBJECT: u32 = 6;
}

/// Closes an array or object (never a string index: the table is smaller).
pub const END: u32 = u32::MAX;

/// An encoded value.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Tape {
    pub ops: Vec<u32>,
    pub nums: Vec<f64>,
    /// The string table's text; `spans` holds (start, length) pairs in UTF-16 units.
    pub text: String,
    pub spans: Vec<u32>,
}

/// Encode `value`; fails (InvalidOption "result") only on what JS cannot hold
/// as serde-wasm-bindgen would: integers beyond 2^53, non-string map keys.
pub fn encode<T: Serialize + ?Sized>(value: &T) -> Result<Tape, Error> {
    let mut enc = Encoder::default();
    value
        .serialize(&mut enc)
        .map_err(|e| Error::option("result", e.0))?;
    Ok(enc.tape)
}

#[derive(Debug)]
struct TapeError(String);

impl fmt::Display for TapeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for TapeError {}

impl ser::Error for TapeError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        TapeError(msg.to_string())
    }
}

type Res = Result<(), TapeError>;

#[derive(Default)]
struct Encoder {
    tape: Tape,
    /// UTF-16 length of `tape.text`.
    len16: u32,
    /// Index of each `&'static str` (field names, variant names) already in
    /// the table, by address and length: each name is written once.
    statics: HashMap<(usize, usize), u32, BuildHasherDefault<AddressHasher>>,
}

/// The hash of a (address, length) key: a rotate, xor and multiply per word
/// (a name is looked up for every field written; with std's SipHash the
/// lookups were about half of the encoder's time in a W1 profile).
#[derive(Default)]
struct AddressHasher(u64);

impl Hasher for AddressHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(b.into());
        }
    }
    fn write_usize(&mut self, v: usize) {
        self.write_u64(v as u64);
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = (self.0.rotate_left(5) ^ v).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
}

impl Encoder {
    #[inline(never)] // written for every report type: one copy, not one per field
    fn push_string(&mut self, s: &str) -> u32 {
        let n16 = if s.is_ascii() {
            s.len()
        } else {
            s.encode_utf16().count()
        } as u32;
        let index = (self.tape.spans.len() / 2) as u32;
        self.tape.text.push_str(s);
        self.tape.spans.extend([self.len16, n16]);
        self.len16 += n16;
        index
    }

    #[inline(never)]
    fn static_string(&mut self, s: &'static str) -> u32 {
        let key = (s.as_ptr() as usize, s.len());
        if let Some(&i) = self.statics.get(&key) {
            return i;
        }
        let i = self.push_string(s);
        self.statics.insert(key, i);
        i
    }

    #[inline(never)]
    fn number(&mut self, v: f64) {
        self.tape.ops.push(op::NUMBER);
        self.tape.nums.push(v);
    }

    /// `{ variant: ` of a non-unit variant (closed by an extra END).
    fn open_variant(&mut self, variant: &'static str) {
        let k = self.static_string(variant);
        self.tape.ops.extend([op::OBJECT, k]);
    }

    /// `{ variant: [` or `{ variant: {` (`container` ARRAY or OBJECT), closed by two END.
    fn variant_of(&mut self, variant: &'static str, container: u32) -> Compound<'_> {
        self.open_variant(variant);
        self.tape.ops.push(container);
        Compound { enc: self, ends: 2 }
    }
}

/// 2^53 - 1, JS's Number.MAX_SAFE_INTEGER.
const MAX_SAFE: u64 = (1 << 53) - 1;

fn out_of_range(v: impl fmt::Display) -> TapeError {
    TapeError(format!("{v} can't be represented as a JavaScript number"))
}

/// An array or object being written; `ends` is how many END close it (2 for
/// a variant's `{ name: [...] }` or `{ name: {...} }`).
struct Compound<'a> {
    enc: &'a mut Encoder,
    ends: usize,
}

impl Compound<'_> {
    fn close(self) -> Res {
        for _ in 0..self.ends {
            self.enc.tape.ops.push(END);
        }
        Ok(())
    }
}

/// Serializer methods of the types whose every value is an f64.
macro_rules! exact_numbers {
    ($($method:ident($ty:ty);)*) => {$(
        fn $method(self, v: $ty) -> Res {
            self.serialize_f64(v.into())
        }
    )*};
}

impl<'a> ser::Serializer for &'a mut Encoder {
    type Ok = ();
    type Error = TapeError;
    type SerializeSeq = Compound<'a>;
    type SerializeTuple = Compound<'a>;
    type SerializeTupleStruct = Compound<'a>;
    type SerializeTupleVariant = Compound<'a>;
    type SerializeMap = Compound<'a>;
    type SerializeStruct = Compound<'a>;
    type SerializeStructVariant = Compound<'a>;

    fn serialize_bool(self, v: bool) -> Res {
        self.tape.ops.push(if v { op::TRUE } else { op::FALSE });
        Ok(())
    }
    exact_numbers! {
        serialize_i8(i8);
        serialize_i16(i16);
        serialize_i32(i32);
        serialize_u8(u8);
        serialize_u16(u16);
        serialize_u32(u32);
        serialize_f32(f32);
    }
    fn serialize_i64(self, v: i64) -> Res {
        if v.unsigned_abs() > MAX_SAFE {
            return Err(out_of_range(v));
        }
        self.serialize_f64(v as f64)
    }
    fn serialize_u64(self, v: u64) -> Res {
        if v > MAX_SAFE {
            return Err(out_of_range(v));
        }
        self.serialize_f64(v as f64)
    }
    fn serialize_i128(self, v: i128) -> Res {
        match i64::try_from(v) {
            Ok(v) => self.serialize_i64(v),
            Err(_) => Err(out_of_range(v)),
        }
    }
    fn serialize_u128(self, v: u128) -> Res {
        match u64::try_from(v) {
            Ok(v) => self.serialize_u64(v),
            Err(_) => Err(out_of_range(v)),
        }
    }
    fn serialize_f64(self, v: f64) -> Res {
        self.number(v);
        Ok(())
    }
    fn serialize_char(self, v: char) -> Res {
        self.serialize_str(v.encode_utf8(&mut [0; 4]))
    }
    fn serialize_str(self, v: &str) -> Res {
        let i = self.push_string(v);
        self.tape.ops.extend([op::STRING, i]);
        Ok(())
    }
    fn serialize_bytes(self, v: &[u8]) -> Res {
        self.tape.ops.push(op::ARRAY);
        for &b in v {
            self.number(b.into());
        }
        self.tape.ops.push(END);
        Ok(())
    }
    fn serialize_none(self) -> Res {
        self.serialize_unit()
    }
    fn serialize_some<T: ?Sized + Serialize>(self, value: &T) -> Res {
        value.serialize(self)
    }
    fn serialize_unit(self) -> Res {
        self.tape.ops.push(op::NULL);
        Ok(())
    }
    fn serialize_unit_struct(self, _name: &'static str) -> Res {
        self.serialize_unit()
    }
    fn serialize_unit_variant(
        self,
        _name: &'static str,
        _index: u32,
        variant: &'static str,
    ) -> Res {
        let i = self.static_string(variant);
        self.tape.ops.extend([op::STRING, i]);
        Ok(())
    }
    fn serialize_newtype_struct<T: ?Sized + Serialize>(
        self,
        _name: &'static str,
        value: &T,
    ) -> Res {
        value.serialize(self)
    }
    fn serialize_newtype_variant<T: ?Sized + Serialize>(
        self,
        _name: &'static str,
        _index: u32,
        variant: &'static str,
        value: &T,
    ) -> Res {
        self.open_variant(variant);
        value.serialize(&mut *self)?;
        self.tape.ops.push(END);
        Ok(())
    }
    fn serialize_seq(self, _len: Option<usize>) -> Result<Compound<'a>, TapeError> {
        self.tape.ops.push(op::ARRAY);
        Ok(Compound { enc: self, ends: 1 })
    }
    fn serialize_tuple(self, len: usize) -> Result<Compound<'a>, TapeError> {
        self.serialize_seq(Some(len))
    }
    fn serialize_tuple_struct(
        self,
        _name: &'static str,
        len: usize,
    ) -> Result<Compound<'a>, TapeError> {
        self.serialize_seq(Some(len))
    }
    fn serialize_tuple_variant(
        self,
        _name: &'static str,
        _index: u32,
        variant: &'static str,
        _len: usize,
    ) -> Result<Compound<'a>, TapeError> {
        Ok(self.variant_of(variant, op::ARRAY))
    }
    fn serialize_map(self, _len: Option<usize>) -> Result<Compound<'a>, TapeError> {
        self.tape.ops.push(op::OBJECT);
        Ok(Compound { enc: self, ends: 1 })
    }
    fn serialize_struct(self, _name: &'static str, _len: usize) -> Result<Compound<'a>, TapeError> {
        self.serialize_map(None)
    }
    fn serialize_struct_variant(
        self,
        _name: &'static str,
        _index: u32,
        variant: &'static str,
        _len: usize,
    ) -> Result<Compound<'a>, TapeError> {
        Ok(self.variant_of(variant, op::OBJECT))
    }
}

/// The element-by-element compounds: each element is a value.
macro_rules! elements {
    ($($trait:ident :: $method:ident),*) => {$(
        impl ser::$trait for Compound<'_> {
            type Ok = ();
            type Error = TapeError;
            fn $method<T: ?Sized + Serialize>(&mut self, value: &T) -> Res {
                value.serialize(&mut *self.enc)
            }
            fn end(self) -> Res {
                self.close()
            }
        }
    )*};
}

elements!(
    SerializeSeq::serialize_element,
    SerializeTuple::serialize_element,
    SerializeTupleStruct::serialize_field,
    SerializeTupleVariant::serialize_field
);

impl ser::SerializeMap for Compound<'_> {
    type Ok = ();
    type Error = TapeError;
    fn serialize_key<T: ?Sized + Serialize>(&mut self, key: &T) -> Res {
        let i = key.serialize(KeyEncoder(self.enc))?;
        self.enc.tape.ops.push(i);
        Ok(())
    }
    fn serialize_value<T: ?Sized + Serialize>(&mut self, value: &T) -> Res {
        value.serialize(&mut *self.enc)
    }
    fn end(self) -> Res {
        self.close()
    }
}

/// The field-by-field compounds: a key, then its value.
macro_rules! fields {
    ($($trait:ident),*) => {$(
        impl ser::$trait for Compound<'_> {
            type Ok = ();
            type Error = TapeError;
            fn serialize_field<T: ?Sized + Serialize>(&mut self, key: &'static str, value: &T) -> Res {
                let k = self.enc.static_string(key);
                self.enc.tape.ops.push(k);
                value.serialize(&mut *self.enc)
            }
            fn end(self) -> Res {
                self.close()
            }
        }
    )*};
}

fields!(SerializeStruct, SerializeStructVariant);

/// A map key: a string (or char, or a string-like enum variant) -> its index.
struct KeyEncoder<'a>(&'a mut Encoder);

fn key_error() -> TapeError {
    TapeError("Map key is not a string and cannot be an object key".into())
}

/// Methods of KeyEncoder that refuse their value (it cannot be an object key).
macro_rules! not_a_key {
    ($($method:ident($($arg:ty),*) -> $ok:ty;)*) => {$(
        fn $method(self, $(_: $arg),*) -> Result<$ok, TapeError> {
            Err(key_error())
        }
    )*};
}

type Never = ser::Impossible<u32, TapeError>;

impl ser::Serializer for KeyEncoder<'_> {
    type Ok = u32;
    type Error = TapeError;
    type SerializeSeq = Never;
    type SerializeTuple = Never;
    type SerializeTupleStruct = Never;
    type SerializeTupleVariant = Never;
    type SerializeMap = Never;
    type SerializeStruct = Never;
    type SerializeStructVariant = Never;

    fn serialize_str(self, v: &str) -> Result<u32, TapeError> {
        Ok(self.0.push_string(v))
    }
    fn serialize_char(self, v: char) -> Result<u32, TapeError> {
        Ok(self.0.push_string(v.encode_utf8(&mut [0; 4])))
    }
    fn serialize_unit_variant(
        self,
        _n: &'static str,
        _i: u32,
        variant: &'static str,
    ) -> Result<u32, TapeError> {
        Ok(self.0.static_string(variant))
    }
    fn serialize_newtype_struct<T: ?Sized + Serialize>(
        self,
        _n: &'static str,
        v: &T,
    ) -> Result<u32, TapeError> {
        v.serialize(self)
    }
    fn serialize_some<T: ?Sized + Serialize>(self, _: &T) -> Result<u32, TapeError> {
        Err(key_error())
    }
    fn serialize_newtype_variant<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<u32, TapeError> {
        Err(key_error())
    }
    not_a_key! {
        serialize_bool(bool) -> u32;
        serialize_i8(i8) -> u32;
        serialize_i16(i16) -> u32;
        serialize_i32(i32) -> u32;
        serialize_i64(i64) -> u32;
        serialize_u8(u8) -> u32;
        serialize_u16(u16) -> u32;
        serialize_u32(u32) -> u32;
        serialize_u64(u64) -> u32;
        serialize_f32(f32) -> u32;
        serialize_f64(f64) -> u32;
        serialize_bytes(&[u8]) -> u32;
        serialize_none() -> u32;
        serialize_unit() -> u32;
        serialize_unit_struct(&'static str) -> u32;
        serialize_seq(Option<usize>) -> Never;
        serialize_tuple(usize) -> Never;
        serialize_tuple_struct(&'static str, usize) -> Never;
        serialize_tuple_variant(&'static str, u32, &'static str, usize) -> Never;
        serialize_map(Option<usize>) -> Never;
        serialize_struct(&'static str, usize) -> Never;
        serialize_struct_variant(&'static str, u32, &'static str, usize) -> Never;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Serialize;
    use serde_json::{json, Value};
    use std::collections::BTreeMap;

    /// `const NAME = value;` lines of a JS module (decimal or 0x hex), in order.
    fn js_consts(js: &str) -> Vec<(String, u32)> {
        js.lines()
            .filter_map(|l| {
                let (name, v) = l.strip_prefix("const ")?.split_once(" = ")?;
                let v = v.trim().strip_suffix(';')?;
                let v = match v.strip_prefix("0x") {
                    Some(h) => u32::from_str_radix(h, 16).ok()?,
                    None => v.parse().ok()?,
                };
                Some((name.to_string(), v))
            })
            .collect()
    }

    /// The op codes and END as this module defines them, read from its own source
    /// (`pub mod op { pub const NAME: u32 = n; .. }` and `pub const END: u32 = u32::MAX;`).
    fn rust_consts(rs: &str) -> Vec<(String, u32)> {
        let start = rs.find("pub mod op {").expect("pub mod op");
        let body = &rs[start..start + rs[start..].find('}').expect("end of op")];
        let mut out: Vec<(String, u32)> = body
            .lines()
            .filter_map(|l| {
                let (name, v) = l
                    .trim()
                    .strip_prefix("pub const ")?
                    .split_once(": u32 = ")?;
                Some((name.to_string(), v.strip_suffix(';')?.parse().ok()?))
            })
            .collect();
        assert!(rs.contains("pub const END: u32 = u32::MAX;"));
        out.push(("END".to_string(), END));
        out
    }

    /// The op codes are defined here; www/js/tape.js repeats them (it must stay a
    /// self-contained snippet) and this test holds the two copies equal.
    #[test]
    fn the_js_decoder_has_the_same_op_codes() {
        let rs = rust_consts(include_str!("tape.rs"));
        let js = js_consts(include_str!("../www/js/tape.js"));
        // The source reader sees the module's own constants.
        let own = [
            ("NULL", op::NULL),
            ("TRUE", op::TRUE),
            ("FALSE", op::FALSE),
            ("NUMBER", op::NUMBER),
            ("STRING", op::STRING),
            ("ARRAY", op::ARRAY),
            ("OBJECT", op::OBJECT),
            ("END", END),
        ];
        let own: Vec<(String, u32)> = own.iter().map(|(n, v)| (n.to_string(), *v)).collect();
        assert_eq!(rs, own);
        assert_eq!(
            js, rs,
            "www/js/tape.js's op codes differ from src/tape.rs's"
        );
        // And it notices a difference.
        let changed =
            include_str!("../www/js/tape.js").replace("const OBJECT = 6;", "const OBJECT = 7;");
        assert_ne!(js_consts(&changed), rs);
    }

    /// The tape read back as JSON (a Rust copy of www/js/tape.js; NaN and
    /// infinities, which JSON lacks, become the strings "NaN", "inf", "-inf").
    fn decode(t: &Tape) -> Value {
        decode_keys(t).0
    }

    /// The value and its keys in tape order, if it is an object.
    fn decode_keys(t: &Tape) -> (Value, Vec<String>) {
        let units: Vec<u16> = t.text.encode_utf16().collect();
        let strs: Vec<String> = t
            .spans
            .chunks(2)
            .map(|s| String::from_utf16(&units[s[0] as usize..(s[0] + s[1]) as usize]).unwrap())
            .collect();
        let (mut o, mut n) = (0, 0);
        let mut keys = Vec::new();
        fn value(
            t: &Tape,
            strs: &[String],
            o: &mut usize,
            n: &mut usize,
            keys: Option<&mut Vec<String>>,
        ) -> Value {
            let code = t.ops[*o];
            *o += 1;
            match code {
                op::NULL => Value::Null,
                op::TRUE => Value::Bool(true),
                op::FALSE => Value::Bool(false),
                op::NUMBER => {
                    let v = t.nums[*n];
                    *n += 1;
                    match serde_json::Number::from_f64(v) {
                        Some(x) if v.fract() != 0.0 || v.abs() > 9007199254740991.0 => {
                            Value::Number(x)
                        }
                        Some(_) => json!(v as i64),
                        None if v.is_nan() => json!("NaN"),
                        None => json!(if v > 0.0 { "inf" } else { "-inf" }),
                    }
                }
                op::STRING => {
                    let i = t.ops[*o] as usize;
                    *o += 1;
                    Value::String(strs[i].clone())
                }
                op::ARRAY => {
                    let mut a = Vec::new();
                    while t.ops[*o] != END {
                        a.push(value(t, strs, o, n, None));
                    }
                    *o += 1;
                    Value::Array(a)
                }
                op::OBJECT => {
                    let mut m = serde_json::Map::new();
                    let mut keys = keys;
                    loop {
                        let k = t.ops[*o];
                        *o += 1;
                        if k == END {
                            break;
                        }
                        let v = value(t, strs, o, n, None);
                        if let Some(keys) = keys.as_deref_mut() {
                            keys.push(strs[k as usize].clone());
                        }
                        m.insert(strs[k as usize].clone(), v);
                    }
                    Value::Object(m)
                }
                other => panic!("bad op {other}"),
            }
        }
        let v = value(t, &strs, &mut o, &mut n, Some(&mut keys));
        assert_eq!(o, t.ops.len(), "the whole tape is one value");
        assert_eq!(n, t.nums.len(), "every number is read");
        (v, keys)
    }

    #[derive(Serialize)]
    enum Kind {
        Unit,
        New(f64),
        Pair(u8, &'static str),
        Named { a: bool, b: Option<i32> },
    }

    #[derive(Serialize)]
    struct Inner {
        x_deg: f64,
        label: String,
    }

    #[derive(Serialize)]
    struct Outer {
        count: usize,
        items: Vec<Inner>,
        kinds: Vec<Kind>,
        none: Option<f64>,
        unit: (),
        tuple: (i8, f32),
        map: BTreeMap<String, i64>,
        #[serde(skip_serializing_if = "Option::is_none")]
        skipped: Option<u8>,
        #[serde(flatten)]
        extra: BTreeMap<&'static str, u16>,
        ch: char,
        bytes: serde_bytes_like::Bytes,
    }

    mod serde_bytes_like {
        pub struct Bytes(pub Vec<u8>);
        impl serde::Serialize for Bytes {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_bytes(&self.0)
            }
        }
    }

    #[test]
    fn values_read_back_as_json_would_write_them() {
        let v = Outer {
            count: 3,
            items: vec![
                Inner {
                    x_deg: 1.5,
                    label: "δa = 2 deg, α → β".into(),
                },
                Inner {
                    x_deg: -0.25,
                    label: String::new(),
                },
            ],
            kinds: vec![
                Kind::Unit,
                Kind::New(2.5),
                Kind::Pair(7, "s"),
                Kind::Named { a: true, b: None },
                Kind::Named {
                    a: false,
                    b: Some(-4),
                },
            ],
            none: None,
            unit: (),
            tuple: (-3, 0.5),
            map: [("k1".to_string(), -9), ("k2".to_string(), 1 << 40)].into(),
            skipped: None,
            extra: [("flat", 12u16)].into(),
            ch: '€',
            bytes: serde_bytes_like::Bytes(vec![0, 255]),
        };
        let t = encode(&v).unwrap();
        let want = json!({
            "count": 3,
            "items": [{ "x_deg": 1.5, "label": "δa = 2 deg, α → β" }, { "x_deg": -0.25, "label": "" }],
            "kinds": ["Unit", { "New": 2.5 }, { "Pair": [7, "s"] }, { "Named": { "a": true, "b": null } }, { "Named": { "a": false, "b": -4 } }],
            "none": null,
            "unit": null,
            "tuple": [-3, 0.5],
            "map": { "k1": -9, "k2": 1099511627776i64 },
            "flat": 12,
            "ch": "€",
            "bytes": [0, 255],
        });
        assert_eq!(decode(&t), want);
        // the key order is the field order
        let keys = decode_keys(&t).1;
        assert_eq!(
            keys,
            ["count", "items", "kinds", "none", "unit", "tuple", "map", "flat", "ch", "bytes"]
        );
    }

    #[test]
    fn each_field_name_is_in_the_table_once() {
        let v: Vec<Inner> = (0..50)
            .map(|k| Inner {
                x_deg: k as f64,
                label: "a".into(),
            })
            .collect();
        let t = encode(&v).unwrap();
        // x_deg, label once each, then the 50 labels
        assert_eq!(t.spans.len() / 2, 2 + 50);
        assert_eq!(t.nums.len(), 50);
    }

    #[test]
    fn non_finite_numbers_and_negative_zero_are_kept() {
        let t = encode(&[f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -0.0]).unwrap();
        assert_eq!(
            t.ops,
            [
                op::ARRAY,
                op::NUMBER,
                op::NUMBER,
                op::NUMBER,
                op::NUMBER,
                END
            ]
        );
        assert!(t.nums[0].is_nan());
        assert_eq!(t.nums[1..3], [f64::INFINITY, f64::NEG_INFINITY]);
        assert!(t.nums[3] == 0.0 && t.nums[3].is_sign_negative());
    }

    #[test]
    fn utf16_spans_of_non_ascii_strings() {
        let t = encode(&["a", "αβ", "𝛿x", "z"]).unwrap();
        // 𝛿 is two UTF-16 units
        assert_eq!(t.spans, [0, 1, 1, 2, 3, 3, 6, 1]);
        assert_eq!(decode(&t), json!(["a", "αβ", "𝛿x", "z"]));
    }

    /// JSON of the value with non-finite numbers as decode() writes them.
    fn json_of<T: Serialize>(v: &T) -> Value {
        fn fix(v: Value) -> Value {
            match v {
                Value::Array(a) => Value::Array(a.into_iter().map(fix).collect()),
                Value::Object(m) => {
                    Value::Object(m.into_iter().map(|(k, v)| (k, fix(v))).collect())
                }
                Value::Number(x) => match x.as_f64() {
                    Some(f) if f.fract() == 0.0 && f.abs() <= 9007199254740991.0 => json!(f as i64),
                    _ => Value::Number(x),
                },
                other => other,
            }
        }
        fix(serde_json::to_value(v).unwrap())
    }

    #[test]
    fn a_branch_diagram_and_a_pss_set_read_back_as_their_json() {
        use crate::model::{Controls, ModelOptions};
        let ac = crate::parse_aircraft(crate::presets::preset("paper-fighter").unwrap()).unwrap();
        let so = crate::branch::SweepOptions {
            pss: crate::pss::PssOptions {
                alpha_range_deg: ac.alpha_range_deg,
                ..Default::default()
            },
            ..Default::default()
        };
        let u = Controls::from_deg(4.0, 0.0, 0.0);
        let r = crate::branch::sweep(&ac.model, &ModelOptions::default(), &u, &so).unwrap();
        let rep = crate::report::SweepReport::new(&u, &r);
        let t = encode(&rep).unwrap();
        assert!(
            t.nums.iter().all(|x| x.is_finite()),
            "this report has no NaN, so JSON is an oracle"
        );
        assert_eq!(decode(&t), json_of(&rep));
        let u18 = Controls::from_deg(4.0, 18.0, 0.0);
        let pss = crate::pss::find_all(&ac.model, &ModelOptions::default(), &u18, &so.pss).unwrap();
        assert!(pss.states.len() >= 3);
        let set = crate::report::PssSetReport::new(&u18, &pss);
        assert_eq!(decode(&encode(&set).unwrap()), json_of(&set));
    }

    #[test]
    fn what_js_cannot_hold_is_an_error() {
        for e in [
            encode(&(1u64 << 53)).unwrap_err(),
            encode(&(-(1i64 << 53))).unwrap_err(),
            encode(&BTreeMap::from([(1, 2)])).unwrap_err(),
        ] {
            assert_eq!(e.kind(), "InvalidOption");
        }
        assert_eq!(
            decode(&encode(&((1u64 << 53) - 1)).unwrap()),
            json!(9007199254740991i64)
        );
        assert_eq!(
            decode(&encode(&(-(1i64 << 53) + 1)).unwrap()),
            json!(-9007199254740991i64)
        );
    }
}
