//! The DBC file of the bus, generated from the message table, so that standard CAN tools
//! (cantools, SavvyCAN, Vector CANdb++) decode the frames exactly as this crate does.
//!
//! `hil-bridge/ftc-bus.dbc` is this function's output, checked in; the test `tests/dbc.rs`
//! fails when the two differ (`UPDATE_DBC=1 cargo test -p hil-bridge --features std --test
//! dbc` rewrites the file) and parses the file on its own to hold every frame and signal
//! against [`MESSAGES`].
//!
//! Every signal is big-endian (`@0`, Motorola order in DBC terms), so its DBC start bit is
//! its most significant bit: byte `msb / 8`, bit `7 − msb % 8` of that byte.

use std::fmt::Write;
use std::string::String;

use crate::wire::{MessageClass, MessageSpec, Node, Signal, SignalKind, MESSAGES};

/// The DBC start bit of a big-endian signal whose most significant bit is `msb` (counted
/// from bit 7 of byte 0).
pub const fn motorola_start_bit(msb: u8) -> u8 {
    (msb / 8) * 8 + (7 - msb % 8)
}

fn receivers(spec: &MessageSpec) -> String {
    let names: std::vec::Vec<&str> = match spec.class {
        MessageClass::Command => std::vec![spec_ace(spec).name()],
        MessageClass::Feedback | MessageClass::Sensor | MessageClass::Cockpit => {
            std::vec![Node::Fcc.name()]
        }
        MessageClass::Monitor => std::vec![Node::Cockpit.name()],
        MessageClass::Status | MessageClass::Heartbeat => Node::ALL
            .iter()
            .filter(|node| **node != spec.producer)
            .map(|node| node.name())
            .collect(),
    };
    names.join(",")
}

fn spec_ace(spec: &MessageSpec) -> Node {
    Node::ace_of_group(usize::from(
        spec.id.saturating_sub(crate::wire::COMMAND_BASE_ID),
    ))
}

fn range(signal: &Signal) -> (String, String) {
    match signal.kind {
        SignalKind::Float => ("0".into(), "0".into()),
        SignalKind::Signed => (
            std::format!("{}", signal.scaling().min()),
            std::format!("{}", signal.scaling().max()),
        ),
        SignalKind::Unsigned => {
            let max = if signal.bits >= 64 {
                u64::MAX
            } else {
                (1u64 << signal.bits) - 1
            };
            ("0".into(), std::format!("{max}"))
        }
    }
}

fn comment(spec: &MessageSpec) -> String {
    match spec.class {
        MessageClass::Command | MessageClass::Feedback => {
            let what = if spec.class == MessageClass::Command {
                "Actuator commands"
            } else {
                "Measured actuator positions u_ac"
            };
            let names: std::vec::Vec<&str> = spec.signals.iter().skip(2).map(|s| s.name).collect();
            std::format!(
                "{what} ({}); packed layout: byte 0 message code, byte 1 data type 100, three big-endian int16; raw -32768 = no value",
                names.join(", ")
            )
        }
        MessageClass::Sensor if spec.data_type.is_packed() => {
            "Sensor data; packed layout: byte 0 message code, byte 1 data type 100, three big-endian int16; raw -32768 = no value".into()
        }
        MessageClass::Sensor => "Sensor data; CANaerospace FLOAT".into(),
        MessageClass::Cockpit => {
            "Cockpit controls for the FCC; packed layout: byte 0 message code, byte 1 data type 100, three big-endian int16; raw -32768 = no value (an autopilot target with no value selects the manual mode of its axis)".into()
        }
        MessageClass::Monitor if spec.id == crate::wire::EVALUATION_ID => {
            "FCC fault monitoring, round robin: input k mod 24 in cycle k; its monitoring state, reconfiguration stage, saturation, decision i_k, and log10 of theta and J_th (raw -32767 = 0, -32768 = no channel)".into()
        }
        MessageClass::Monitor if spec.id == crate::wire::SENSOR_MONITOR_ID => {
            "FCC flight-sensor monitoring, round robin: sensor k mod 16 in cycle k; its state, flown on its analytical estimate, identified fault type, whether the sensor relations indicate a fault no single sensor explains, and the fault's value (IEEE 754: bias or drift rate in the sensor's SI unit, stuck reading, noise factor)".into()
        }
        MessageClass::Monitor => {
            "FCC fault identification, round robin: input k mod 24 in cycle k; identified type, confidence, value (stuck position or amplitude in rad or throttle fraction, runaway rate in rad/s, or remaining efficiency) and oscillation frequency".into()
        }
        MessageClass::Status if spec.data_type.is_packed() => {
            "FCC fault state of every input channel, two bits each, input 0 first".into()
        }
        MessageClass::Status => {
            "FCC status: reconfiguration stage in the service-code byte, cycle counter as payload".into()
        }
        MessageClass::Heartbeat => std::format!("Heartbeat of node {}", spec.producer.name()),
    }
}

/// The DBC text of the whole message table.
pub fn generate() -> String {
    let mut out = String::new();
    // Writing to a String cannot fail.
    let _ = write_dbc(&mut out);
    out
}

// The sections in the order DBC readers expect them.
fn write_dbc(out: &mut String) -> std::fmt::Result {
    write_header(out)?;
    write_messages(out)?;
    write_comments(out)?;
    write_value_tables(out)?;
    write_value_types(out)
}

/// Version, symbols, bus timing and the nodes.
fn write_header(out: &mut String) -> std::fmt::Result {
    writeln!(out, "VERSION \"ftc-bus 1\"")?;
    writeln!(out)?;
    writeln!(out, "NS_ :")?;
    for section in ["CM_", "BA_DEF_", "BA_", "VAL_", "SIG_VALTYPE_"] {
        writeln!(out, "\t{section}")?;
    }
    writeln!(out)?;
    writeln!(out, "BS_:")?;
    writeln!(out)?;
    let nodes: std::vec::Vec<&str> = Node::ALL.iter().map(|n| n.name()).collect();
    writeln!(out, "BU_: {}", nodes.join(" "))
}

/// Every message (`BO_`) with its signals (`SG_`).
fn write_messages(out: &mut String) -> std::fmt::Result {
    for spec in &MESSAGES {
        writeln!(out)?;
        writeln!(
            out,
            "BO_ {} {}: 8 {}",
            spec.id,
            spec.name,
            spec.producer.name()
        )?;
        let receivers = receivers(spec);
        for signal in spec.signals {
            let sign = if signal.kind == SignalKind::Signed {
                '-'
            } else {
                '+'
            };
            let (min, max) = range(signal);
            writeln!(
                out,
                " SG_ {} : {}|{}@0{} ({},{}) [{}|{}] \"{}\" {}",
                signal.name,
                motorola_start_bit(signal.msb),
                signal.bits,
                sign,
                signal.factor,
                signal.offset,
                min,
                max,
                signal.unit,
                receivers
            )?;
        }
    }
    Ok(())
}

/// The comments (`CM_`) of the bus, its nodes and its messages.
fn write_comments(out: &mut String) -> std::fmt::Result {
    writeln!(out)?;
    writeln!(
        out,
        "CM_ \"FTC HIL actuator bus: CANaerospace 1.7 identifiers and data types; see docs/bus.md. Every frame is 8 bytes, big-endian, sent once per FCC cycle with the cycle number mod 256 as message code.\";"
    )?;
    for node in Node::ALL {
        writeln!(
            out,
            "CM_ BU_ {} \"CANaerospace node ID {}\";",
            node.name(),
            node.id()
        )?;
    }
    for spec in &MESSAGES {
        writeln!(out, "CM_ BO_ {} \"{}\";", spec.id, comment(spec))?;
    }
    Ok(())
}

/// The names of enumerated signals' values (`VAL_`).
fn write_value_tables(out: &mut String) -> std::fmt::Result {
    for spec in &MESSAGES {
        match spec.class {
            MessageClass::Status if spec.data_type.is_packed() => {
                for signal in spec.signals.iter().skip(2) {
                    writeln!(
                        out,
                        "VAL_ {} {} 3 \"unmonitored\" 2 \"failed\" 1 \"suspected\" 0 \"healthy\" ;",
                        spec.id, signal.name
                    )?;
                }
            }
            MessageClass::Heartbeat => writeln!(
                out,
                "VAL_ {} node_state 3 \"failed\" 2 \"degraded\" 1 \"operational\" 0 \"initialising\" ;",
                spec.id
            )?,
            MessageClass::Monitor if spec.id == crate::wire::SENSOR_MONITOR_ID => {
                let sensors: std::vec::Vec<String> = fcc::fdd::sensors::FlightSensor::ALL
                    .iter()
                    .rev()
                    .map(|s| std::format!("{} \"{}\"", s.index(), s.name()))
                    .collect();
                writeln!(out, "VAL_ {} sensor {} ;", spec.id, sensors.join(" "))?;
                writeln!(
                    out,
                    "VAL_ {} sensor_state 2 \"isolated\" 1 \"suspected\" 0 \"healthy\" ;",
                    spec.id
                )?;
                writeln!(
                    out,
                    "VAL_ {} fault_type 5 \"loss_of_signal\" 4 \"noise_increase\" 3 \"stuck\" 2 \"drift\" 1 \"bias\" 0 \"none\" ;",
                    spec.id
                )?;
            }
            MessageClass::Monitor => {
                let inputs: std::vec::Vec<String> = fcc::inputs::Input::ALL
                    .iter()
                    .rev()
                    .map(|input| std::format!("{} \"{}\"", input.index(), input.name()))
                    .collect();
                writeln!(out, "VAL_ {} input {} ;", spec.id, inputs.join(" "))?;
                if spec.id == crate::wire::EVALUATION_ID {
                    writeln!(
                        out,
                        "VAL_ {} monitoring_state 7 \"unmonitored\" 4 \"cleared\" 3 \"identified\" 2 \"isolated\" 1 \"detected\" 0 \"healthy\" ;",
                        spec.id
                    )?;
                    writeln!(
                        out,
                        "VAL_ {} reconfiguration_stage 4 \"excluded\" 3 \"compensated\" 2 \"awaiting_normal\" 1 \"readmitting\" 0 \"nominal\" ;",
                        spec.id
                    )?;
                } else {
                    writeln!(
                        out,
                        "VAL_ {} fault_type 7 \"disconnected\" 6 \"runaway_then_stuck\" 5 \"engine_failure\" 4 \"oscillatory\" 3 \"loss_of_efficiency\" 2 \"runaway\" 1 \"stuck\" 0 \"none\" ;",
                        spec.id
                    )?;
                }
            }
            _ => {}
        }
    }
    Ok(())
}

/// The float signals (`SIG_VALTYPE_`; every other signal is an integer).
fn write_value_types(out: &mut String) -> std::fmt::Result {
    for spec in &MESSAGES {
        for signal in spec.signals.iter().filter(|s| s.kind == SignalKind::Float) {
            writeln!(out, "SIG_VALTYPE_ {} {} : 1;", spec.id, signal.name)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn start_bits_by_hand() {
        // Byte 0 MSB is DBC bit 7; byte 2 MSB (bit 16 big-endian) is 23; byte 4 MSB is 39.
        assert_eq!(motorola_start_bit(0), 7);
        assert_eq!(motorola_start_bit(16), 23);
        assert_eq!(motorola_start_bit(32), 39);
        // The second two-bit fault field starts at bit 5 of byte 2: 21.
        assert_eq!(motorola_start_bit(18), 21);
    }
}
