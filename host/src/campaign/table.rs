//! Run records as Parquet: one row per run, one column per field, written with the `parquet`
//! crate's low-level `SerializedFileWriter` (no Arrow, no compression codecs: the build stays
//! small) and read back with its row API.
//!
//! The schema is [`columns`]: a flat list of named values per record, so a shard's file is
//! readable by any Parquet reader (pandas, polars, DuckDB: `SELECT * FROM 'shard-*.parquet'`).
//! Unsigned 64-bit values (seeds, hashes) are stored as INT64 of the same bits. The file's
//! key-value metadata carries the campaign's fingerprint, so a merge refuses shards of
//! different campaigns.

use std::fs::File;
use std::path::Path;
use std::sync::Arc;

use fcc::inputs::Input;
use ftc_scenario::error::InputError;
use ftc_scenario::TurbulenceSeverity;
use ftc_scenario::{AeroScale, Initial, Uncertainty};
use parquet::basic::{ConvertedType, Repetition, Type as PhysicalType};
use parquet::data_type::{BoolType, ByteArray, ByteArrayType, DoubleType, Int64Type};
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;
use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::file::writer::SerializedFileWriter;
use parquet::record::Field;
use parquet::schema::types::Type;

use crate::campaign::draw::{DrawnFault, RunCase};
use crate::campaign::record::RunRecord;
use crate::campaign::spec::DrawnKind;

/// One cell.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// INT64 (u64 bits).
    U64(u64),
    /// DOUBLE.
    F64(f64),
    /// Optional DOUBLE.
    OptF64(Option<f64>),
    /// UTF-8 string.
    Str(String),
    /// BOOLEAN.
    Bool(bool),
}

fn turbulence_name(t: TurbulenceSeverity) -> &'static str {
    match t {
        TurbulenceSeverity::None => "none",
        TurbulenceSeverity::Light => "light",
        TurbulenceSeverity::Moderate => "moderate",
        TurbulenceSeverity::Severe => "severe",
    }
}

fn turbulence_of(name: &str) -> TurbulenceSeverity {
    match name {
        "light" => TurbulenceSeverity::Light,
        "moderate" => TurbulenceSeverity::Moderate,
        "severe" => TurbulenceSeverity::Severe,
        _ => TurbulenceSeverity::None,
    }
}

/// The columns of a record, in schema order.
pub fn columns(r: &RunRecord) -> Vec<(&'static str, Value)> {
    use Value::*;
    let c = &r.case;
    let u = &c.uncertainty;
    let f = c.fault;
    vec![
        ("run", U64(r.run)),
        ("seed", U64(c.seed)),
        ("scenario_hash", U64(r.scenario_hash)),
        ("error", Str(r.error.clone())),
        ("duration_s", F64(r.duration_s)),
        ("altitude_m", F64(c.initial.altitude_m)),
        ("airspeed_mps", F64(c.initial.airspeed_mps)),
        ("weight_kg", F64(c.initial.weight_kg)),
        ("heading_deg", F64(c.initial.heading_deg)),
        ("flaps_deg", F64(c.initial.flaps_deg)),
        ("temperature_offset_k", F64(c.temperature_offset_k)),
        ("turbulence", Str(turbulence_name(c.turbulence).into())),
        ("mass_scale", F64(u.mass_scale)),
        ("cg_shift_m", F64(u.cg_shift_m)),
        ("inertia_scale_x", F64(u.inertia_scale[0])),
        ("inertia_scale_y", F64(u.inertia_scale[1])),
        ("inertia_scale_z", F64(u.inertia_scale[2])),
        ("aero_cm_alpha", F64(u.aero_scale.cm_alpha)),
        ("aero_cm_q", F64(u.aero_scale.cm_q)),
        ("aero_cl_beta", F64(u.aero_scale.cl_beta)),
        ("aero_cl_p", F64(u.aero_scale.cl_p)),
        ("aero_cn_beta", F64(u.aero_scale.cn_beta)),
        ("aero_cn_r", F64(u.aero_scale.cn_r)),
        (
            "aero_control_effectiveness",
            F64(u.aero_scale.control_effectiveness),
        ),
        ("actuator_tau_scale", F64(u.actuator_tau_scale)),
        (
            "fault_input",
            Str(f.map(|f| f.input.name().to_string()).unwrap_or_default()),
        ),
        (
            "fault_kind",
            Str(f.map(|f| f.kind.name().to_string()).unwrap_or_default()),
        ),
        ("fault_size", OptF64(f.map(|f| f.size))),
        ("fault_onset_s", OptF64(f.map(|f| f.onset_s))),
        ("fault_sign", OptF64(f.map(|f| f.sign))),
        ("fault_frequency_hz", OptF64(f.map(|f| f.frequency_hz))),
        ("t_detect", OptF64(r.t_detect)),
        ("t_isolate", OptF64(r.t_isolate)),
        ("t_identify", OptF64(r.t_identify)),
        ("identified_type", Str(r.identified_type.clone())),
        ("identified_value", OptF64(r.identified_value)),
        ("true_value", OptF64(r.true_value)),
        ("wrong_isolation", Bool(r.wrong_isolation)),
        ("false_alarms", U64(u64::from(r.false_alarms))),
        ("exposure_s", F64(r.exposure_s)),
        ("dev_bank_deg", F64(r.deviation[0])),
        ("dev_pitch_deg", F64(r.deviation[1])),
        ("dev_heading_deg", F64(r.deviation[2])),
        ("dev_altitude_m", F64(r.deviation[3])),
        ("dev_airspeed_mps", F64(r.deviation[4])),
        ("loss_of_control", Bool(r.loss_of_control)),
        ("state_hash", Str(r.state_hash.clone())),
    ]
}

fn dummy() -> RunRecord {
    RunRecord::failed(
        RunCase {
            index: 0,
            seed: 0,
            initial: Initial {
                altitude_m: 0.0,
                airspeed_mps: 0.0,
                heading_deg: 0.0,
                weight_kg: 0.0,
                flaps_deg: 0.0,
            },
            temperature_offset_k: 0.0,
            turbulence: TurbulenceSeverity::None,
            uncertainty: Uncertainty::default(),
            fault: None,
        },
        0,
        String::new(),
    )
}

fn schema() -> Result<Type, parquet::errors::ParquetError> {
    let mut fields = Vec::new();
    for (name, value) in columns(&dummy()) {
        let (physical, repetition, converted) = match value {
            Value::U64(_) => (
                PhysicalType::INT64,
                Repetition::REQUIRED,
                ConvertedType::NONE,
            ),
            Value::F64(_) => (
                PhysicalType::DOUBLE,
                Repetition::REQUIRED,
                ConvertedType::NONE,
            ),
            Value::OptF64(_) => (
                PhysicalType::DOUBLE,
                Repetition::OPTIONAL,
                ConvertedType::NONE,
            ),
            Value::Str(_) => (
                PhysicalType::BYTE_ARRAY,
                Repetition::REQUIRED,
                ConvertedType::UTF8,
            ),
            Value::Bool(_) => (
                PhysicalType::BOOLEAN,
                Repetition::REQUIRED,
                ConvertedType::NONE,
            ),
        };
        fields.push(Arc::new(
            Type::primitive_type_builder(name, physical)
                .with_repetition(repetition)
                .with_converted_type(converted)
                .build()?,
        ));
    }
    Type::group_type_builder("run").with_fields(fields).build()
}

const FINGERPRINT_KEY: &str = "ftc.campaign";

/// Writes `records` (in the order given) to `path`, tagged with the campaign's `fingerprint`.
pub fn write(path: &Path, records: &[RunRecord], fingerprint: &str) -> anyhow::Result<()> {
    let io = |e: parquet::errors::ParquetError| anyhow::anyhow!("{}: {e}", path.display());
    let properties = WriterProperties::builder()
        .set_key_value_metadata(Some(vec![KeyValue::new(
            FINGERPRINT_KEY.to_string(),
            fingerprint.to_string(),
        )]))
        .build();
    let file = File::create(path).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    let mut writer =
        SerializedFileWriter::new(file, Arc::new(schema().map_err(io)?), Arc::new(properties))
            .map_err(io)?;
    let rows: Vec<Vec<(&str, Value)>> = records.iter().map(columns).collect();
    let mut group = writer.next_row_group().map_err(io)?;
    let mut k = 0;
    while let Some(mut column) = group.next_column().map_err(io)? {
        let cells = rows.iter().map(|r| &r[k].1);
        match columns(&dummy())[k].1 {
            Value::U64(_) => {
                let values: Vec<i64> = cells
                    .map(|v| match v {
                        Value::U64(x) => *x as i64,
                        _ => 0,
                    })
                    .collect();
                column
                    .typed::<Int64Type>()
                    .write_batch(&values, None, None)
                    .map_err(io)?;
            }
            Value::F64(_) => {
                let values: Vec<f64> = cells
                    .map(|v| match v {
                        Value::F64(x) => *x,
                        _ => f64::NAN,
                    })
                    .collect();
                column
                    .typed::<DoubleType>()
                    .write_batch(&values, None, None)
                    .map_err(io)?;
            }
            Value::OptF64(_) => {
                let present: Vec<Option<f64>> = cells
                    .map(|v| match v {
                        Value::OptF64(x) => *x,
                        _ => None,
                    })
                    .collect();
                let values: Vec<f64> = present.iter().flatten().copied().collect();
                let levels: Vec<i16> = present.iter().map(|x| i16::from(x.is_some())).collect();
                column
                    .typed::<DoubleType>()
                    .write_batch(&values, Some(&levels), None)
                    .map_err(io)?;
            }
            Value::Str(_) => {
                let values: Vec<ByteArray> = cells
                    .map(|v| match v {
                        Value::Str(s) => ByteArray::from(s.as_str()),
                        _ => ByteArray::from(""),
                    })
                    .collect();
                column
                    .typed::<ByteArrayType>()
                    .write_batch(&values, None, None)
                    .map_err(io)?;
            }
            Value::Bool(_) => {
                let values: Vec<bool> = cells.map(|v| matches!(v, Value::Bool(true))).collect();
                column
                    .typed::<BoolType>()
                    .write_batch(&values, None, None)
                    .map_err(io)?;
            }
        }
        column.close().map_err(io)?;
        k += 1;
    }
    group.close().map_err(io)?;
    writer.close().map_err(io)?;
    Ok(())
}

/// The records of a file and its campaign fingerprint.
pub fn read(path: &Path) -> Result<(Vec<RunRecord>, String), InputError> {
    let origin = path.display().to_string();
    let bad = |e: String| InputError::new(format!("{origin}: {e}"));
    let file = File::open(path).map_err(|e| bad(format!("cannot read: {e}")))?;
    let reader = SerializedFileReader::new(file).map_err(|e| bad(e.to_string()))?;
    let fingerprint = reader
        .metadata()
        .file_metadata()
        .key_value_metadata()
        .and_then(|kv| kv.iter().find(|k| k.key == FINGERPRINT_KEY))
        .and_then(|k| k.value.clone())
        .ok_or_else(|| bad("not a campaign results file (no fingerprint)".into()))?;
    let mut records = Vec::new();
    for row in reader.get_row_iter(None).map_err(|e| bad(e.to_string()))? {
        let row = row.map_err(|e| bad(e.to_string()))?;
        let mut cells = std::collections::HashMap::new();
        for (name, field) in row.get_column_iter() {
            cells.insert(name.clone(), field.clone());
        }
        records.push(from_cells(&cells).map_err(bad)?);
    }
    Ok((records, fingerprint))
}

fn from_cells(cells: &std::collections::HashMap<String, Field>) -> Result<RunRecord, String> {
    let get = |name: &str| cells.get(name).ok_or(format!("missing column `{name}`"));
    let u64_of = |name: &str| match get(name)? {
        Field::Long(v) => Ok(*v as u64),
        other => Err(format!("column `{name}`: {other:?} is not INT64")),
    };
    let f64_of = |name: &str| match get(name)? {
        Field::Double(v) => Ok(*v),
        other => Err(format!("column `{name}`: {other:?} is not DOUBLE")),
    };
    let opt_of = |name: &str| match get(name)? {
        Field::Double(v) => Ok(Some(*v)),
        Field::Null => Ok(None),
        other => Err(format!("column `{name}`: {other:?} is not DOUBLE")),
    };
    let str_of = |name: &str| match get(name)? {
        Field::Str(v) => Ok(v.clone()),
        other => Err(format!("column `{name}`: {other:?} is not a string")),
    };
    let bool_of = |name: &str| match get(name)? {
        Field::Bool(v) => Ok(*v),
        other => Err(format!("column `{name}`: {other:?} is not BOOLEAN")),
    };
    let fault_input = str_of("fault_input")?;
    let fault = if fault_input.is_empty() {
        None
    } else {
        Some(DrawnFault {
            input: Input::from_name(&fault_input)
                .ok_or(format!("unknown input `{fault_input}`"))?,
            kind: DrawnKind::from_name(&str_of("fault_kind")?).ok_or("unknown fault kind")?,
            size: opt_of("fault_size")?.unwrap_or(0.0),
            onset_s: opt_of("fault_onset_s")?.unwrap_or(0.0),
            sign: opt_of("fault_sign")?.unwrap_or(1.0),
            frequency_hz: opt_of("fault_frequency_hz")?.unwrap_or(0.0),
        })
    };
    let run = u64_of("run")?;
    Ok(RunRecord {
        run,
        scenario_hash: u64_of("scenario_hash")?,
        error: str_of("error")?,
        case: RunCase {
            index: run as usize,
            seed: u64_of("seed")?,
            initial: Initial {
                altitude_m: f64_of("altitude_m")?,
                airspeed_mps: f64_of("airspeed_mps")?,
                heading_deg: f64_of("heading_deg")?,
                weight_kg: f64_of("weight_kg")?,
                flaps_deg: f64_of("flaps_deg")?,
            },
            temperature_offset_k: f64_of("temperature_offset_k")?,
            turbulence: turbulence_of(&str_of("turbulence")?),
            uncertainty: Uncertainty {
                mass_scale: f64_of("mass_scale")?,
                cg_shift_m: f64_of("cg_shift_m")?,
                inertia_scale: [
                    f64_of("inertia_scale_x")?,
                    f64_of("inertia_scale_y")?,
                    f64_of("inertia_scale_z")?,
                ],
                aero_scale: AeroScale {
                    cm_alpha: f64_of("aero_cm_alpha")?,
                    cm_q: f64_of("aero_cm_q")?,
                    cl_beta: f64_of("aero_cl_beta")?,
                    cl_p: f64_of("aero_cl_p")?,
                    cn_beta: f64_of("aero_cn_beta")?,
                    cn_r: f64_of("aero_cn_r")?,
                    control_effectiveness: f64_of("aero_control_effectiveness")?,
                },
                actuator_tau_scale: f64_of("actuator_tau_scale")?,
            },
            fault,
        },
        duration_s: f64_of("duration_s")?,
        t_detect: opt_of("t_detect")?,
        t_isolate: opt_of("t_isolate")?,
        t_identify: opt_of("t_identify")?,
        identified_type: str_of("identified_type")?,
        identified_value: opt_of("identified_value")?,
        true_value: opt_of("true_value")?,
        wrong_isolation: bool_of("wrong_isolation")?,
        false_alarms: u64_of("false_alarms")? as u32,
        exposure_s: f64_of("exposure_s")?,
        deviation: [
            f64_of("dev_bank_deg")?,
            f64_of("dev_pitch_deg")?,
            f64_of("dev_heading_deg")?,
            f64_of("dev_altitude_m")?,
            f64_of("dev_airspeed_mps")?,
        ],
        loss_of_control: bool_of("loss_of_control")?,
        state_hash: str_of("state_hash")?,
    })
}

/// A record as one JSON object of its columns, floats as their IEEE-754 bits (so a resumed
/// campaign reads back exactly what it wrote, with any JSON parser).
pub fn to_json(record: &RunRecord) -> String {
    let mut map = serde_json::Map::new();
    for (name, value) in columns(record) {
        let v = match value {
            Value::U64(x) => serde_json::Value::from(x),
            Value::F64(x) => serde_json::Value::from(x.to_bits()),
            Value::OptF64(x) => x.map_or(serde_json::Value::Null, |x| x.to_bits().into()),
            Value::Str(s) => serde_json::Value::from(s),
            Value::Bool(b) => serde_json::Value::from(b),
        };
        map.insert(name.to_string(), v);
    }
    serde_json::Value::Object(map).to_string()
}

/// The record [`to_json`] wrote.
pub fn from_json(text: &str) -> Result<RunRecord, String> {
    let value: serde_json::Value = serde_json::from_str(text).map_err(|e| e.to_string())?;
    let object = value.as_object().ok_or("not a JSON object")?;
    let mut cells = std::collections::HashMap::new();
    for (name, kind) in columns(&dummy()) {
        let v = object.get(name).ok_or(format!("missing `{name}`"))?;
        let bits = || v.as_u64().ok_or(format!("`{name}` is not a whole number"));
        let field = match kind {
            Value::U64(_) => Field::Long(bits()? as i64),
            Value::F64(_) => Field::Double(f64::from_bits(bits()?)),
            Value::OptF64(_) if v.is_null() => Field::Null,
            Value::OptF64(_) => Field::Double(f64::from_bits(bits()?)),
            Value::Str(_) => Field::Str(v.as_str().ok_or(format!("`{name}`"))?.to_string()),
            Value::Bool(_) => Field::Bool(v.as_bool().ok_or(format!("`{name}`"))?),
        };
        cells.insert(name.to_string(), field);
    }
    from_cells(&cells)
}
