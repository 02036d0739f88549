//! The CANaerospace 1.7 data field, and this bus's one deviation from it.
//!
//! Every frame on the bus carries eight data bytes. Two layouts share them:
//!
//! **Standard** (CANaerospace 1.7; used by the altitude, FCC status and heartbeat frames):
//!
//! | byte | field                                                   |
//! |------|---------------------------------------------------------|
//! | 0    | node ID of the sender (0 = broadcast)                   |
//! | 1    | data type                                               |
//! | 2    | service code                                            |
//! | 3    | message code: the rolling counter                       |
//! | 4..8 | payload, big-endian                                     |
//!
//! **Packed** (this bus's user-defined data types 100, 101, 103 and 104; used by the actuator
//! command, actuator position, 3-axis sensor and cockpit frames, the fault summary and the
//! monitor frames):
//!
//! | byte | field                                                   |
//! |------|---------------------------------------------------------|
//! | 0    | message code: the rolling counter                       |
//! | 1    | data type (user-defined, 100–255)                       |
//! | 2..8 | payload, 48 bits, big-endian                            |
//!
//! Why: with CANaerospace's SHORT2 (two 16-bit values in bytes 4..8) the 24 commands and 24
//! positions need 12 + 12 frames a cycle and the whole bus at 100 Hz comes to 51 % of 1 Mbit/s
//! even with the sensors packed (see [`crate::wire::load`]). Three 16-bit values a frame bring
//! it to 40.5 %, which left the room for the cockpit and monitor frames (48.6 % with them). The six bytes come from the node ID and service code: on CAN two nodes may
//! never send the same identifier (arbitration would fail), so each identifier of the message
//! table has one producer and the node ID repeats what the identifier says; the service code
//! carries nothing for normal-operation data. The message code stays, moved to byte 0, because
//! receivers need it to find lost, repeated and stale frames. The data type stays in byte 1,
//! where a CANaerospace tool looks for it, so such a tool sees a user-defined type it does not
//! interpret instead of misreading the payload.

use super::frame::MAX_DLC;

/// CANaerospace data types used on this bus (byte 1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum DataType {
    /// IEEE 754 single precision, standard layout (CANaerospace FLOAT).
    Float = 2,
    /// Four unsigned bytes, standard layout (CANaerospace UCHAR4).
    Uchar4 = 16,
    /// User-defined: three big-endian `i16` in bytes 2..8, counter in byte 0 (packed layout).
    Short3 = 100,
    /// User-defined: 24 two-bit channel states in bytes 2..8, counter in byte 0 (packed layout).
    ChannelStates = 101,
    /// User-defined: standard layout with the reconfiguration stage in the service-code byte
    /// and a `u32` cycle counter as payload.
    FccStatus = 102,
    /// User-defined: one input's fault evaluation in bytes 2..8 (input, state and stage, θ and
    /// J_th as decimal logarithms), counter in byte 0 (packed layout).
    Evaluation = 103,
    /// User-defined: one input's identified fault in bytes 2..8 (input, type, value,
    /// frequency), counter in byte 0 (packed layout).
    Identification = 104,
    /// User-defined: one flight sensor's monitoring in bytes 2..8 (sensor; state, synthetic
    /// flag, fault type and the unexplained flag; value as IEEE 754), counter in byte 0
    /// (packed layout).
    SensorMonitor = 105,
}

impl DataType {
    /// The data type with code `code`, if the bus uses it.
    pub const fn from_code(code: u8) -> Option<DataType> {
        match code {
            2 => Some(DataType::Float),
            16 => Some(DataType::Uchar4),
            100 => Some(DataType::Short3),
            101 => Some(DataType::ChannelStates),
            102 => Some(DataType::FccStatus),
            103 => Some(DataType::Evaluation),
            104 => Some(DataType::Identification),
            105 => Some(DataType::SensorMonitor),
            _ => None,
        }
    }

    /// The code carried in byte 1.
    pub const fn code(self) -> u8 {
        self as u8
    }

    /// True for the packed layout (counter in byte 0, 48-bit payload).
    pub const fn is_packed(self) -> bool {
        matches!(
            self,
            DataType::Short3
                | DataType::ChannelStates
                | DataType::Evaluation
                | DataType::Identification
                | DataType::SensorMonitor
        )
    }
}

/// Byte positions of both layouts.
pub(crate) mod field {
    use core::ops::Range;

    pub const NODE_ID: usize = 0;
    pub const DATA_TYPE: usize = 1;
    pub const SERVICE_CODE: usize = 2;
    pub const MESSAGE_CODE: usize = 3;
    pub const PAYLOAD: Range<usize> = 4..8;

    pub const PACKED_COUNTER: usize = 0;
    pub const PACKED_PAYLOAD: Range<usize> = 2..8;
}

/// Why a data field could not be read as CANaerospace.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PacketError {
    /// The data field is not eight bytes long (every frame of this bus is).
    Length(usize),
}

/// A read (and, over a mutable buffer, write) view of an eight-byte CANaerospace data field.
///
/// [`Packet::new_checked`] checks the length once; no accessor can fail afterwards.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Packet<T: AsRef<[u8]>> {
    buffer: T,
}

impl<T: AsRef<[u8]>> Packet<T> {
    /// A view of `buffer` if it is exactly eight bytes long.
    pub fn new_checked(buffer: T) -> Result<Packet<T>, PacketError> {
        let len = buffer.as_ref().len();
        if len == MAX_DLC {
            Ok(Packet { buffer })
        } else {
            Err(PacketError::Length(len))
        }
    }

    /// The underlying buffer.
    pub fn into_inner(self) -> T {
        self.buffer
    }

    fn byte(&self, index: usize) -> u8 {
        self.buffer.as_ref().get(index).copied().unwrap_or(0)
    }

    /// Byte 0 of the standard layout: the sender's node ID.
    pub fn node_id(&self) -> u8 {
        self.byte(field::NODE_ID)
    }

    /// Byte 1 of both layouts: the data type code.
    pub fn data_type(&self) -> u8 {
        self.byte(field::DATA_TYPE)
    }

    /// Byte 2 of the standard layout: the service code.
    pub fn service_code(&self) -> u8 {
        self.byte(field::SERVICE_CODE)
    }

    /// The rolling counter: byte 3 in the standard layout, byte 0 in the packed one (chosen by
    /// the data type byte).
    pub fn message_code(&self) -> u8 {
        let packed = DataType::from_code(self.data_type()).is_some_and(DataType::is_packed);
        if packed {
            self.byte(field::PACKED_COUNTER)
        } else {
            self.byte(field::MESSAGE_CODE)
        }
    }

    /// Bytes 4..8 of the standard layout as a big-endian word.
    pub fn payload_u32(&self) -> u32 {
        let mut word = [0u8; 4];
        if let Some(bytes) = self.buffer.as_ref().get(field::PAYLOAD) {
            word.copy_from_slice(bytes);
        }
        u32::from_be_bytes(word)
    }

    /// Bytes 2..8 of the packed layout as three big-endian `i16`.
    pub fn packed_i16(&self) -> [i16; 3] {
        let mut values = [0i16; 3];
        if let Some(bytes) = self.buffer.as_ref().get(field::PACKED_PAYLOAD) {
            for (value, pair) in values.iter_mut().zip(bytes.chunks_exact(2)) {
                *value = i16::from_be_bytes([
                    pair.first().copied().unwrap_or(0),
                    pair.get(1).copied().unwrap_or(0),
                ]);
            }
        }
        values
    }

    /// Bytes 2..8 of the packed layout as a big-endian 48-bit word.
    pub fn packed_u48(&self) -> u64 {
        let mut word = [0u8; 8];
        if let (Some(target), Some(bytes)) = (
            word.get_mut(2..8),
            self.buffer.as_ref().get(field::PACKED_PAYLOAD),
        ) {
            target.copy_from_slice(bytes);
        }
        u64::from_be_bytes(word)
    }
}

impl<T: AsRef<[u8]> + AsMut<[u8]>> Packet<T> {
    fn set_byte(&mut self, index: usize, value: u8) {
        if let Some(byte) = self.buffer.as_mut().get_mut(index) {
            *byte = value;
        }
    }

    /// Writes the four header bytes of the standard layout.
    pub fn set_standard_header(
        &mut self,
        node_id: u8,
        data_type: DataType,
        service_code: u8,
        message_code: u8,
    ) {
        self.set_byte(field::NODE_ID, node_id);
        self.set_byte(field::DATA_TYPE, data_type.code());
        self.set_byte(field::SERVICE_CODE, service_code);
        self.set_byte(field::MESSAGE_CODE, message_code);
    }

    /// Writes the two header bytes of the packed layout.
    pub fn set_packed_header(&mut self, data_type: DataType, message_code: u8) {
        self.set_byte(field::PACKED_COUNTER, message_code);
        self.set_byte(field::DATA_TYPE, data_type.code());
    }

    /// Writes bytes 4..8 of the standard layout.
    pub fn set_payload_u32(&mut self, word: u32) {
        if let Some(bytes) = self.buffer.as_mut().get_mut(field::PAYLOAD) {
            bytes.copy_from_slice(&word.to_be_bytes());
        }
    }

    /// Writes bytes 2..8 of the packed layout as three big-endian `i16`.
    pub fn set_packed_i16(&mut self, values: [i16; 3]) {
        if let Some(bytes) = self.buffer.as_mut().get_mut(field::PACKED_PAYLOAD) {
            for (pair, value) in bytes.chunks_exact_mut(2).zip(values) {
                pair.copy_from_slice(&value.to_be_bytes());
            }
        }
    }

    /// Writes bytes 2..8 of the packed layout from the low 48 bits of `word`.
    pub fn set_packed_u48(&mut self, word: u64) {
        let bytes = word.to_be_bytes();
        if let (Some(target), Some(source)) = (
            self.buffer.as_mut().get_mut(field::PACKED_PAYLOAD),
            bytes.get(2..8),
        ) {
            target.copy_from_slice(source);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Altitude 10 000 m as FLOAT from node 6 with counter 0x2A: 10000.0 = 0x461C4000.
    static STANDARD: [u8; 8] = [0x06, 0x02, 0x00, 0x2A, 0x46, 0x1C, 0x40, 0x00];
    // Packed SHORT3, counter 0xFF, values 1, -2, 0x7FFF.
    static PACKED: [u8; 8] = [0xFF, 0x64, 0x00, 0x01, 0xFF, 0xFE, 0x7F, 0xFF];

    #[test]
    fn deconstruct_standard() {
        let packet = Packet::new_checked(&STANDARD[..]).unwrap();
        assert_eq!(packet.node_id(), 6);
        assert_eq!(packet.data_type(), DataType::Float.code());
        assert_eq!(packet.service_code(), 0);
        assert_eq!(packet.message_code(), 0x2A);
        assert_eq!(f32::from_bits(packet.payload_u32()), 10_000.0);
    }

    #[test]
    fn deconstruct_packed() {
        let packet = Packet::new_checked(&PACKED[..]).unwrap();
        assert_eq!(packet.message_code(), 0xFF);
        assert_eq!(packet.packed_i16(), [1, -2, 0x7FFF]);
        assert_eq!(packet.packed_u48(), 0x0001_FFFE_7FFF);
    }

    #[test]
    fn construct_both_layouts() {
        let mut bytes = [0u8; 8];
        let mut packet = Packet::new_checked(&mut bytes[..]).unwrap();
        packet.set_standard_header(6, DataType::Float, 0, 0x2A);
        packet.set_payload_u32(10_000.0f32.to_bits());
        assert_eq!(bytes, STANDARD);

        let mut bytes = [0u8; 8];
        let mut packet = Packet::new_checked(&mut bytes[..]).unwrap();
        packet.set_packed_header(DataType::Short3, 0xFF);
        packet.set_packed_i16([1, -2, 0x7FFF]);
        assert_eq!(bytes, PACKED);
        let mut packet = Packet::new_checked(&mut bytes[..]).unwrap();
        packet.set_packed_u48(0x0001_FFFE_7FFF);
        assert_eq!(bytes, PACKED);
    }

    #[test]
    fn only_eight_bytes_are_a_packet() {
        assert_eq!(
            Packet::new_checked(&STANDARD[..7]),
            Err(PacketError::Length(7))
        );
        assert_eq!(
            Packet::new_checked(&[0u8; 9][..]),
            Err(PacketError::Length(9))
        );
        for code in 0..=255u8 {
            if let Some(data_type) = DataType::from_code(code) {
                assert_eq!(data_type.code(), code);
            }
        }
    }
}
