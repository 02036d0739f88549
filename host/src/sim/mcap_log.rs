//! The run as an MCAP file (`--log mcap`: `log.mcap`), for Foxglove and the other tools that
//! read MCAP: typed channels, each described by a JSON Schema, with messages JSON-encoded and
//! stamped with the simulated time (ns).
//!
//! | topic | schema | one message |
//! |---|---|---|
//! | `/aircraft/state` | `ftc.AircraftState` | per cycle: the CSV log's aircraft columns |
//! | `/fcc/inputs` | `ftc.Inputs` | per cycle: per input `u`, `u_applied` (ũ), `u_ac`, `r`, `theta`, `j_th`, `i`, `state`, `stage`, as log.csv |
//! | `/fcc/sensors` | `ftc.SensorMonitoring` | per cycle: per flight sensor `state`, `synthetic`, `fault`, `value`; the relations' `r`, `j_th`; the decision |
//! | `/cockpit` | `ftc.Cockpit` | per cycle: the pilot's inputs and the selected modes, as the FCC received them |
//! | `/timing` | `ftc.Timing` | per cycle: its index, frames exchanged, the wall time of its step |
//! | `/faults` | `ftc.FaultEvent` | per event: a scheduled or injected fault beginning or ending, a channel's or sensor's monitoring state changing |
//! | `/can` | `ftc.CanFrame` | per frame: both directions, as received |
//!
//! The per-cycle channels are the CSV log's row split by subject (`super::output::log_row`,
//! the one statement of the columns); a value the CSV leaves empty (or NaN) is `null`.
//!
//! Memory is bounded over any flight: the writer holds one chunk (4 MiB of messages before
//! zstd) and the summary's per-chunk index; a file goes on in the next part (`log-2.mcap`,
//! ...) once it has taken [`PART_BYTES`] of messages, so the index too stays bounded (about a
//! thousand chunks). Each part is a whole MCAP file with every schema and channel; Foxglove
//! opens several at once.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use fcc::control::autopilot::{LateralMode, LongitudinalMode, ThrustMode};
use fcc::fdd::sensors::relations::Relation;
use fcc::fdd::sensors::FlightSensor;
use fcc::inputs::Input;
use serde_json::{json, Map, Value};

use super::output::{log_columns, log_row, Cell};
use super::run::{BusFrame, CycleRecord};

/// Messages (before compression) a part of the log takes before the next begins: a thousand
/// chunks' worth.
pub const PART_BYTES: u64 = 1000 * CHUNK_BYTES;

/// A chunk's messages before compression.
const CHUNK_BYTES: u64 = 4 << 20;

/// Where a log column goes.
#[derive(Clone, Debug)]
enum Target {
    Time,
    State(String),
    Input(&'static str, String),
    Sensor(&'static str, String),
    Relation(&'static str, String),
    RelationDecision,
}

fn target_of(column: &str) -> Target {
    if column == "t" {
        return Target::Time;
    }
    if column == "relation.decision" {
        return Target::RelationDecision;
    }
    let Some((head, field)) = column.split_once('.') else {
        return Target::State(column.to_string());
    };
    if let Some(input) = Input::ALL.iter().find(|i| i.name() == head) {
        return Target::Input(input.name(), field.to_string());
    }
    if let Some(sensor) = FlightSensor::ALL.iter().find(|s| s.name() == head) {
        return Target::Sensor(sensor.name(), field.to_string());
    }
    if let Some((name, field)) = field.split_once('.') {
        if let Some(relation) = Relation::ALL.iter().find(|r| r.name() == name) {
            return Target::Relation(relation.name(), field.to_string());
        }
    }
    Target::State(column.to_string())
}

fn value_of(cell: &Cell) -> Value {
    match cell {
        Cell::Num(v) if v.is_finite() => json!(v),
        Cell::Code(_, name) => json!(name),
        Cell::Num(_) | Cell::Missing => Value::Null,
    }
}

/// The schema of a field the CSV log may leave empty: a number or a name, or null.
fn field_schema(field: &str) -> Value {
    if matches!(field, "state" | "stage" | "fault" | "lateral_mode") {
        json!({"type": ["string", "null"]})
    } else {
        json!({"type": ["number", "null"]})
    }
}

fn object_schema(title: &str, properties: Map<String, Value>) -> Value {
    let required: Vec<&String> = properties.keys().collect();
    json!({"title": title, "type": "object", "properties": properties, "required": required})
}

fn nested(properties: &mut Map<String, Value>, key: &str, field: &str) {
    let entry = properties
        .entry(key.to_string())
        .or_insert_with(|| json!({"type": "object", "properties": {}}));
    if let Some(fields) = entry.get_mut("properties").and_then(Value::as_object_mut) {
        fields.insert(field.to_string(), field_schema(field));
    }
}

/// The channels and their JSON Schemas, in topic order.
fn schemas(targets: &[Target]) -> Vec<(&'static str, &'static str, Value)> {
    let time = || json!({"type": "number", "description": "simulated time (s)"});
    let mut state = Map::new();
    let mut inputs = Map::new();
    let mut sensors = Map::new();
    let mut relations = Map::new();
    for target in targets {
        match target {
            Target::Time => {}
            Target::State(key) => {
                state.insert(key.clone(), field_schema(key));
            }
            Target::Input(input, field) => nested(&mut inputs, input, field),
            Target::Sensor(sensor, field) => nested(&mut sensors, sensor, field),
            Target::Relation(relation, field) => nested(&mut relations, relation, field),
            Target::RelationDecision => {}
        }
    }
    state.insert("t".into(), time());
    inputs.insert("t".into(), time());
    sensors.insert("t".into(), time());
    sensors.insert(
        "relations".into(),
        json!({"type": "object", "properties": relations}),
    );
    sensors.insert(
        "relation_decision".into(),
        json!({"type": "integer", "description": "bit k: relation k confirmed"}),
    );
    let number = || json!({"type": "number"});
    let maybe = || json!({"type": ["number", "null"]});
    let text = || json!({"type": "string"});
    let mut cockpit = Map::new();
    for key in [
        "stick_roll",
        "stick_pitch",
        "pedals",
        "throttle_lever_left",
        "throttle_lever_right",
        "speed_brake_lever",
    ] {
        cockpit.insert(key.into(), number());
    }
    for key in ["lateral_mode", "longitudinal_mode", "thrust_mode"] {
        cockpit.insert(key.into(), text());
    }
    for key in ["heading_hold_deg", "altitude_hold_m", "airspeed_hold_mps"] {
        cockpit.insert(key.into(), maybe());
    }
    cockpit.insert("t".into(), time());
    let mut timing = Map::new();
    timing.insert("t".into(), time());
    timing.insert("cycle".into(), json!({"type": "integer"}));
    timing.insert("frames".into(), json!({"type": "integer"}));
    timing.insert(
        "step_wall_us".into(),
        json!({"type": "number", "description": "wall time of the cycle's step (µs)"}),
    );
    let mut fault = Map::new();
    fault.insert("t".into(), time());
    fault.insert("target".into(), text());
    fault.insert(
        "event".into(),
        json!({"type": "string", "enum": ["fault_on", "fault_off", "injected", "state"]}),
    );
    fault.insert("state".into(), json!({"type": ["string", "null"]}));
    fault.insert("previous".into(), json!({"type": ["string", "null"]}));
    fault.insert("fault".into(), json!({"type": ["object", "null"]}));
    let mut frame = Map::new();
    frame.insert("t".into(), time());
    frame.insert("id".into(), json!({"type": "integer"}));
    frame.insert("name".into(), json!({"type": ["string", "null"]}));
    frame.insert(
        "direction".into(),
        json!({"type": "string", "enum": ["to_fcc", "from_fcc"]}),
    );
    frame.insert(
        "data".into(),
        json!({"type": "array", "items": {"type": "integer"}}),
    );
    frame.insert("hex".into(), text());
    vec![
        (
            "/aircraft/state",
            "ftc.AircraftState",
            object_schema("ftc.AircraftState", state),
        ),
        (
            "/fcc/inputs",
            "ftc.Inputs",
            object_schema("ftc.Inputs", inputs),
        ),
        (
            "/fcc/sensors",
            "ftc.SensorMonitoring",
            object_schema("ftc.SensorMonitoring", sensors),
        ),
        (
            "/cockpit",
            "ftc.Cockpit",
            object_schema("ftc.Cockpit", cockpit),
        ),
        ("/timing", "ftc.Timing", object_schema("ftc.Timing", timing)),
        (
            "/faults",
            "ftc.FaultEvent",
            object_schema("ftc.FaultEvent", fault),
        ),
        ("/can", "ftc.CanFrame", object_schema("ftc.CanFrame", frame)),
    ]
}

/// The channel ids, in the order of [`schemas`].
#[derive(Clone, Copy, Debug)]
struct Channels {
    state: u16,
    inputs: u16,
    sensors: u16,
    cockpit: u16,
    timing: u16,
    faults: u16,
    can: u16,
}

/// What a cycle brings besides its record.
#[derive(Clone, Copy, Debug)]
pub struct CycleExtras<'a> {
    /// The cycle's index.
    pub cycle: u64,
    /// Its frames, both directions, as received.
    pub frames: &'a [BusFrame],
    /// The wall time of its step (µs).
    pub step_wall_us: f64,
}

fn mcap_error(e: mcap::McapError) -> std::io::Error {
    std::io::Error::other(e)
}

/// Part `part` (1 the first) of the log whose first file is `first`: `log.mcap`,
/// `log-2.mcap`, ...
pub fn mcap_part_path(first: &Path, part: u32) -> PathBuf {
    if part <= 1 {
        return first.to_path_buf();
    }
    let stem = first.file_stem().and_then(|s| s.to_str()).unwrap_or("log");
    first.with_file_name(format!("{stem}-{part}.mcap"))
}

/// The MCAP log being written (see the module's doc).
pub struct McapLog {
    writer: mcap::Writer<BufWriter<File>>,
    channels: Channels,
    targets: Vec<Target>,
    cells: Vec<Cell>,
    /// The scheduled faults' beginnings and ends, by time; `next_event` the first not written.
    schedule: Vec<(f64, Value)>,
    next_event: usize,
    /// Each input's and sensor's monitoring state in the last cycle, by target name.
    states: BTreeMap<&'static str, Option<&'static str>>,
    sequence: u32,
    first_path: PathBuf,
    part: u32,
    part_bytes: u64,
    bytes_in_part: u64,
}

impl std::fmt::Debug for McapLog {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("McapLog")
    }
}

fn open(
    path: &Path,
    targets: &[Target],
) -> std::io::Result<(mcap::Writer<BufWriter<File>>, Channels)> {
    let file = BufWriter::new(ftc_scenario::output::create(path)?);
    let mut writer = mcap::WriteOptions::new()
        .profile("")
        .library(concat!("ftc ", env!("CARGO_PKG_VERSION")))
        .compression(Some(mcap::Compression::Zstd))
        // One thread: the run's own threads are the caller's to choose.
        .compression_threads(0)
        .chunk_size(Some(CHUNK_BYTES))
        .create(file)
        .map_err(mcap_error)?;
    let mut ids = Vec::new();
    for (topic, name, schema) in schemas(targets) {
        let data = serde_json::to_vec(&schema)?;
        let schema_id = writer
            .add_schema(name, "jsonschema", &data)
            .map_err(mcap_error)?;
        ids.push(
            writer
                .add_channel(schema_id, topic, "json", &BTreeMap::new())
                .map_err(mcap_error)?,
        );
    }
    let id = |k: usize| ids.get(k).copied().unwrap_or(0);
    let channels = Channels {
        state: id(0),
        inputs: id(1),
        sensors: id(2),
        cockpit: id(3),
        timing: id(4),
        faults: id(5),
        can: id(6),
    };
    Ok((writer, channels))
}

impl McapLog {
    /// Creates `path` with every schema and channel, the scenario's fault schedule ready to be
    /// written as the run reaches each time.
    pub fn create(path: &Path, scenario: &ftc_scenario::Scenario) -> std::io::Result<McapLog> {
        let targets: Vec<Target> = log_columns().iter().map(|c| target_of(c)).collect();
        let (writer, channels) = open(path, &targets)?;
        let mut schedule = Vec::new();
        for fault in &scenario.actuator_fault {
            let detail = serde_json::to_value(fault)?;
            let target = fault.input.name().to_string();
            schedule.push((
                fault.t_on_s,
                fault_event(fault.t_on_s, &target, "fault_on", &detail),
            ));
            if let Some(t_off) = fault.t_off_s {
                schedule.push((t_off, fault_event(t_off, &target, "fault_off", &detail)));
            }
        }
        for fault in &scenario.sensor_fault {
            let detail = serde_json::to_value(fault)?;
            let target = detail
                .get("sensor")
                .and_then(Value::as_str)
                .unwrap_or("sensor")
                .to_string();
            schedule.push((
                fault.t_on_s,
                fault_event(fault.t_on_s, &target, "fault_on", &detail),
            ));
            if let Some(t_off) = fault.t_off_s {
                schedule.push((t_off, fault_event(t_off, &target, "fault_off", &detail)));
            }
        }
        schedule.sort_by(|a, b| a.0.total_cmp(&b.0));
        Ok(McapLog {
            writer,
            channels,
            cells: Vec::with_capacity(targets.len()),
            targets,
            schedule,
            next_event: 0,
            states: BTreeMap::new(),
            sequence: 0,
            first_path: path.to_path_buf(),
            part: 1,
            part_bytes: PART_BYTES,
            bytes_in_part: 0,
        })
    }

    /// The same log going on in a new part every `bytes` of messages, so that a test sees
    /// parts without flying hours.
    #[cfg(test)]
    fn with_part_bytes(mut self, bytes: u64) -> McapLog {
        self.part_bytes = bytes.max(1);
        self
    }

    fn message(&mut self, channel: u16, t_s: f64, value: &Value) -> std::io::Result<()> {
        let data = serde_json::to_vec(value)?;
        let time_ns = (t_s * 1e9).round().max(0.0) as u64;
        let header = mcap::records::MessageHeader {
            channel_id: channel,
            sequence: self.sequence,
            log_time: time_ns,
            publish_time: time_ns,
        };
        self.sequence = self.sequence.wrapping_add(1);
        self.bytes_in_part = self.bytes_in_part.saturating_add(data.len() as u64);
        self.writer
            .write_to_known_channel(&header, &data)
            .map_err(mcap_error)
    }

    /// Closes a full part and opens the next, with every schema and channel again.
    fn next_part(&mut self) -> std::io::Result<()> {
        let path = mcap_part_path(&self.first_path, self.part.saturating_add(1));
        let (writer, channels) = open(&path, &self.targets)?;
        let mut full = std::mem::replace(&mut self.writer, writer);
        full.finish().map_err(mcap_error)?;
        self.channels = channels;
        self.part = self.part.saturating_add(1);
        self.bytes_in_part = 0;
        Ok(())
    }

    /// A fault injected at run time (from the web panel), at `t_s`.
    pub fn fault_injected(
        &mut self,
        t_s: f64,
        fault: &ftc_scenario::ActuatorFault,
    ) -> std::io::Result<()> {
        let detail = serde_json::to_value(fault)?;
        let event = fault_event(t_s, fault.input.name(), "injected", &detail);
        self.message(self.channels.faults, t_s, &event)
    }

    /// Appends one cycle.
    pub fn write(&mut self, record: &CycleRecord, extras: &CycleExtras<'_>) -> std::io::Result<()> {
        if self.bytes_in_part >= self.part_bytes {
            self.next_part()?;
        }
        let t = record.t_s;
        let mut cells = std::mem::take(&mut self.cells);
        log_row(record, &mut cells);
        let mut state = Map::new();
        let mut inputs = Map::new();
        let mut sensors = Map::new();
        let mut relations = Map::new();
        let mut decision = Value::Null;
        let mut changes = Vec::new();
        for (target, cell) in self.targets.iter().zip(&cells) {
            let value = value_of(cell);
            match target {
                Target::Time => {}
                Target::State(key) => {
                    state.insert(key.clone(), value);
                }
                Target::Input(name, field) | Target::Sensor(name, field) => {
                    if field == "state" {
                        let now = match cell {
                            Cell::Code(_, state) => Some(*state),
                            _ => None,
                        };
                        let before = self.states.insert(name, now);
                        if before.is_some_and(|before| before != now) {
                            changes.push((*name, now, before.flatten()));
                        }
                    }
                    let group = if matches!(target, Target::Input(..)) {
                        &mut inputs
                    } else {
                        &mut sensors
                    };
                    insert_nested(group, name, field, value);
                }
                Target::Relation(name, field) => insert_nested(&mut relations, name, field, value),
                // A bit field: an integer, as its schema says.
                Target::RelationDecision => {
                    decision = match cell {
                        Cell::Num(v) if v.is_finite() => json!(*v as u64),
                        _ => Value::Null,
                    }
                }
            }
        }
        self.cells = cells;
        state.insert("t".into(), json!(t));
        inputs.insert("t".into(), json!(t));
        sensors.insert("t".into(), json!(t));
        sensors.insert("relations".into(), Value::Object(relations));
        sensors.insert("relation_decision".into(), decision);
        let channels = self.channels;
        self.message(channels.state, t, &Value::Object(state))?;
        self.message(channels.inputs, t, &Value::Object(inputs))?;
        self.message(channels.sensors, t, &Value::Object(sensors))?;
        self.message(channels.cockpit, t, &cockpit(t, record))?;
        let timing = json!({
            "t": t,
            "cycle": extras.cycle,
            "frames": extras.frames.len(),
            "step_wall_us": extras.step_wall_us,
        });
        self.message(channels.timing, t, &timing)?;
        while let Some((at, event)) = self.schedule.get(self.next_event) {
            if *at > t {
                break;
            }
            // Stamped with the cycle that first flies it, its own time in the message.
            let event = event.clone();
            self.next_event += 1;
            self.message(channels.faults, t, &event)?;
        }
        for (target, now, before) in changes {
            let event = json!({
                "t": t, "target": target, "event": "state", "state": now, "previous": before,
                "fault": null,
            });
            self.message(channels.faults, t, &event)?;
        }
        for frame in extras.frames {
            self.message(channels.can, t, &can_frame(t, frame))?;
        }
        Ok(())
    }

    /// Writes the summary and footer of the last part.
    pub fn finish(mut self) -> std::io::Result<()> {
        self.writer.finish().map_err(mcap_error)?;
        Ok(())
    }
}

fn insert_nested(group: &mut Map<String, Value>, name: &str, field: &str, value: Value) {
    if let Some(fields) = group
        .entry(name.to_string())
        .or_insert_with(|| Value::Object(Map::new()))
        .as_object_mut()
    {
        fields.insert(field.to_string(), value);
    }
}

fn fault_event(t_s: f64, target: &str, event: &str, detail: &Value) -> Value {
    json!({"t": t_s, "target": target, "event": event, "state": null, "previous": null,
           "fault": detail})
}

fn finite(value: f32) -> Value {
    if value.is_finite() {
        json!(value)
    } else {
        Value::Null
    }
}

fn cockpit(t: f64, record: &CycleRecord) -> Value {
    let pilot = &record.cockpit.pilot;
    let modes = &record.cockpit.modes;
    let (lateral, heading) = match modes.lateral {
        LateralMode::RateCommandBankHold => ("rate_command", Value::Null),
        LateralMode::HeadingHold { heading_rad } => {
            ("heading_hold", finite(heading_rad.to_degrees()))
        }
    };
    let (longitudinal, altitude) = match modes.longitudinal {
        LongitudinalMode::RateCommandAttitudeHold => ("rate_command", Value::Null),
        LongitudinalMode::AltitudeHold { altitude_m } => ("altitude_hold", finite(altitude_m)),
    };
    let (thrust, airspeed) = match modes.thrust {
        ThrustMode::Manual => ("manual", Value::Null),
        ThrustMode::AirspeedHold { airspeed_mps } => ("airspeed_hold", finite(airspeed_mps)),
    };
    json!({
        "t": t,
        "stick_roll": finite(pilot.stick_roll),
        "stick_pitch": finite(pilot.stick_pitch),
        "pedals": finite(pilot.pedals),
        "throttle_lever_left": finite(pilot.throttle_levers[0]),
        "throttle_lever_right": finite(pilot.throttle_levers[1]),
        "speed_brake_lever": finite(pilot.speed_brake_lever),
        "lateral_mode": lateral,
        "longitudinal_mode": longitudinal,
        "thrust_mode": thrust,
        "heading_hold_deg": heading,
        "altitude_hold_m": altitude,
        "airspeed_hold_mps": airspeed,
    })
}

fn can_frame(t: f64, frame: &BusFrame) -> Value {
    let data = frame.frame.data();
    let hex: String = data.iter().map(|b| format!("{b:02X}")).collect();
    let name = hil_bridge::Repr::parse(&frame.frame)
        .ok()
        .map(|repr| repr.message.spec().name);
    json!({
        "t": t,
        "id": frame.frame.id(),
        "name": name,
        "direction": frame.direction.name(),
        "data": data,
        "hex": hex,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::run::Simulation;

    /// Messages per topic in one MCAP file, read with the crate's own stream reader.
    fn counts(path: &Path) -> BTreeMap<String, usize> {
        let bytes = std::fs::read(path).unwrap();
        let mut counts = BTreeMap::new();
        for message in mcap::MessageStream::new(&bytes).unwrap() {
            *counts
                .entry(message.unwrap().channel.topic.clone())
                .or_insert(0) += 1;
        }
        counts
    }

    #[test]
    fn a_long_log_goes_on_in_whole_parts_with_every_channel() {
        let text = "name = \"mcap\"\nseed = 3\nduration_s = 3.0\n\
                    [initial]\naltitude_m = 10000.0\nairspeed_mps = 240.0\n\
                    [[actuator_fault]]\ninput = \"rudder\"\nkind = \"stuck_at\"\nposition = 0.05\nt_on_s = 1.0\n";
        let loaded = ftc_scenario::from_text(text, "mcap").unwrap();
        let dir = std::env::temp_dir().join(format!("ftc-mcap-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let first = dir.join("log.mcap");
        // A part every 200 kB of messages: a few parts in 300 cycles.
        let mut log = McapLog::create(&first, &loaded.scenario)
            .unwrap()
            .with_part_bytes(200_000);
        let mut sim = Simulation::new(&loaded).unwrap();
        sim.keep_cycle_frames();
        while !sim.finished() {
            let record = *sim.step();
            let extras = CycleExtras {
                cycle: sim.cycle() - 1,
                frames: sim.cycle_frames(),
                step_wall_us: 1.0,
            };
            log.write(&record, &extras).unwrap();
        }
        log.finish().unwrap();
        let mut total: BTreeMap<String, usize> = BTreeMap::new();
        let mut parts = 0;
        for part in 1.. {
            let path = mcap_part_path(&first, part);
            if !path.exists() {
                break;
            }
            parts += 1;
            let counts = counts(&path);
            // Every part is a whole file with the per-cycle channels.
            assert!(counts.contains_key("/fcc/inputs"), "{part}: {counts:?}");
            for (topic, n) in counts {
                *total.entry(topic).or_insert(0) += n;
            }
        }
        assert!(parts >= 3, "{parts} parts");
        assert_eq!(total["/fcc/inputs"], 300);
        assert_eq!(total["/aircraft/state"], 300);
        assert_eq!(total["/can"], 300 * sim.cycle_frames().len());
        // The stuck rudder's beginning, and its channel's detection at least.
        assert!(total["/faults"] >= 2, "{total:?}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
