//! The nodes of the bus: who sends which frames (each identifier has exactly one producer, so
//! CAN arbitration never meets two senders of one identifier), with their CANaerospace node
//! IDs, and the state each node reports in its heartbeat.

/// A node of the bus, with its CANaerospace node ID.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum Node {
    /// The flight control computer.
    Fcc = 1,
    /// Actuator control electronics 1 (inputs 0–5).
    Ace1 = 2,
    /// Actuator control electronics 2 (inputs 6–11).
    Ace2 = 3,
    /// Actuator control electronics 3 (inputs 12–17).
    Ace3 = 4,
    /// Actuator control electronics 4 (inputs 18–23).
    Ace4 = 5,
    /// Air data and inertial reference unit (every sensor frame).
    Adiru = 6,
    /// The cockpit's controls and displays: sidestick, pedals, levers and the flight control
    /// panel send the cockpit frames; the fault monitoring display reads the monitor frames.
    Cockpit = 7,
}

impl Node {
    /// Every node, in node-ID order.
    pub const ALL: [Node; 7] = [
        Node::Fcc,
        Node::Ace1,
        Node::Ace2,
        Node::Ace3,
        Node::Ace4,
        Node::Adiru,
        Node::Cockpit,
    ];

    /// The CANaerospace node ID.
    pub const fn id(self) -> u8 {
        self as u8
    }

    /// The node's name as the DBC file writes it.
    pub const fn name(self) -> &'static str {
        match self {
            Node::Fcc => "FCC",
            Node::Ace1 => "ACE1",
            Node::Ace2 => "ACE2",
            Node::Ace3 => "ACE3",
            Node::Ace4 => "ACE4",
            Node::Adiru => "ADIRU",
            Node::Cockpit => "COCKPIT",
        }
    }

    /// The actuator node that drives command frame `group` (0..8).
    pub const fn ace_of_group(group: usize) -> Node {
        match group / 2 {
            0 => Node::Ace1,
            1 => Node::Ace2,
            2 => Node::Ace3,
            _ => Node::Ace4,
        }
    }

    /// The node's position in [`Node::ALL`] (node ID − 1): the offset of its heartbeat from
    /// [`super::HEARTBEAT_BASE_ID`] and from the first heartbeat row of the table.
    pub(crate) const fn index(self) -> usize {
        (self as usize).saturating_sub(1)
    }
}

/// A node's own state, as its heartbeat reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum NodeState {
    /// Starting up; its data is not yet valid.
    Initialising = 0,
    /// Running normally.
    Operational = 1,
    /// Running with a fault of its own.
    Degraded = 2,
    /// Failed; its data must not be used.
    Failed = 3,
}

impl NodeState {
    /// The code in the heartbeat's first payload byte.
    pub(crate) const fn code(self) -> u8 {
        self as u8
    }

    /// The state of code `code`, `None` for an undefined code.
    pub(crate) const fn from_code(code: u8) -> Option<NodeState> {
        match code {
            0 => Some(NodeState::Initialising),
            1 => Some(NodeState::Operational),
            2 => Some(NodeState::Degraded),
            3 => Some(NodeState::Failed),
            _ => None,
        }
    }
}
