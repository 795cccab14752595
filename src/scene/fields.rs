//! The keys each section of a scene accepts, read from the serde derive of the spec
//! structs (so the list of valid keys has one source of truth: the structs themselves).

use std::fmt;

use serde::Deserialize;
use serde::de::{self, Visitor};

use super::section::{extra_keys, text_keys};
use super::spec::{DriveSpec, RunSpec, SceneSpec, StepSpec};
use crate::model::registry::{self, Section};

/// A deserializer that only records the field names a derived `Deserialize` asks for.
struct Capture {
    fields: &'static [&'static str],
}

#[derive(Debug)]
struct Stop;

impl fmt::Display for Stop {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("field capture")
    }
}

impl std::error::Error for Stop {}

impl de::Error for Stop {
    fn custom<T: fmt::Display>(_msg: T) -> Self {
        Self
    }
}

impl<'de> de::Deserializer<'de> for &mut Capture {
    type Error = Stop;

    fn deserialize_any<V: Visitor<'de>>(self, _visitor: V) -> Result<V::Value, Stop> {
        Err(Stop)
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        fields: &'static [&'static str],
        _visitor: V,
    ) -> Result<V::Value, Stop> {
        self.fields = fields;
        Err(Stop)
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf
        option unit unit_struct newtype_struct seq tuple tuple_struct map enum identifier
        ignored_any
    }
}

/// The field names of a struct with a derived `Deserialize`.
fn fields_of<'de, T: Deserialize<'de>>() -> &'static [&'static str] {
    let mut capture = Capture { fields: &[] };
    let _ = T::deserialize(&mut capture);
    capture.fields
}

/// The keys accepted at the top level of a scene.
#[must_use]
pub fn top_level() -> &'static [&'static str] {
    fields_of::<SceneSpec>()
}

/// The keys accepted in section `name` (`"vehicle"`, ..., `"drive.steps"` for the entries of
/// `[[drive.steps]]`); `None` for a name that is not a section. The parameter sections'
/// keys are the registry's.
#[must_use]
pub fn section(name: &str) -> Option<Vec<&'static str>> {
    if let Some(s) = Section::of(name) {
        let mut keys = text_keys(s).to_vec();
        keys.extend(super::section::raw_keys(s));
        keys.extend(extra_keys(s));
        keys.extend(registry::keys(s));
        return Some(keys);
    }
    Some(
        match name {
            "drive" => fields_of::<DriveSpec>(),
            "run" => fields_of::<RunSpec>(),
            "drive.steps" => fields_of::<StepSpec>(),
            "ground.patch" => super::ground::PATCH_KEYS,
            _ => return None,
        }
        .to_vec(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn field_lists_come_from_the_structs() {
        assert!(top_level().contains(&"vehicle") && top_level().contains(&"name"));
        let v = section("vehicle").unwrap_or_default();
        assert!(v.contains(&"contact_length") && v.contains(&"sprocket_power"));
        assert!(v.contains(&"name") && v.contains(&"use") && !v.contains(&"phi"));
        assert!(section("soil").unwrap_or_default().contains(&"phi"));
        let s = section("solver").unwrap_or_default();
        assert!(s.contains(&"tension") && s.contains(&"shear_box_correction"));
        assert!(section("drive.steps").unwrap_or_default().contains(&"at"));
        assert!(section("nonsense").is_none());
    }
}
