//! The `[fcc]` table of a scenario or campaign file: which FCC architecture flies it.
//!
//! ```toml
//! [fcc]
//! allocation = "wls"          # redistributed (default) | wls
//! inner_loop = "ndi"          # ndi (default) | indi | direct
//! autothrottle = false        # default true; false: the throttles follow the levers
//! ```
//!
//! The names are the firmware's own ([`fcc::control::distribution::Allocator`],
//! [`fcc::InnerLoop`], deserialised as they are), so a file, the command line and the firmware
//! cannot drift apart. An absent table or key is today's architecture; an unknown key or name
//! is an error that lists the ones accepted.

use fcc::control::distribution::Allocator;
use fcc::{FccConfig, InnerLoop};
use serde::de::value::{Error as ValueError, StrDeserializer};
use serde::de::IntoDeserializer;
use serde::{Deserialize, Serialize};

/// The FCC architecture a file asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FccArchitecture {
    /// The control allocation.
    #[serde(default)]
    pub allocation: Allocator,
    /// The inner loop.
    #[serde(default)]
    pub inner_loop: InnerLoop,
    /// The autothrottle holds the mission's airspeed in the normal laws (the direct law has
    /// none); false: the throttles follow the levers.
    #[serde(default = "on")]
    pub autothrottle: bool,
}

fn on() -> bool {
    true
}

impl Default for FccArchitecture {
    /// The redistributed pseudo-inverse, NDI, the autothrottle on.
    fn default() -> FccArchitecture {
        FccArchitecture {
            allocation: Allocator::default(),
            inner_loop: InnerLoop::default(),
            autothrottle: true,
        }
    }
}

impl FccArchitecture {
    /// True for today's architecture (redistributed pseudo-inverse, NDI): files that name
    /// none write none.
    pub fn is_default(&self) -> bool {
        *self == FccArchitecture::default()
    }

    /// Sets the architecture in `config`.
    pub fn apply(&self, config: &mut FccConfig) {
        config.allocation = self.allocation;
        config.inner_loop = self.inner_loop;
        config.autothrottle = self.autothrottle;
    }

    /// A short label for reports: `redistributed+ndi`, `wls+ndi`, `direct`, with
    /// `+manual-thrust` when the autothrottle is off.
    pub fn label(&self) -> String {
        let mut label = match self.inner_loop {
            InnerLoop::Direct => name_of(&self.inner_loop),
            _ => format!(
                "{}+{}",
                name_of(&self.allocation),
                name_of(&self.inner_loop)
            ),
        };
        if !self.autothrottle && self.inner_loop != InnerLoop::Direct {
            label.push_str("+manual-thrust");
        }
        label
    }
}

/// The file name of a value (its serde name).
fn name_of<T: Serialize>(value: &T) -> String {
    serde_json::to_value(value)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

/// A value by its file name (`"wls"`), for the command line; the error lists the names.
fn by_name<'de, T: Deserialize<'de>>(name: &'de str) -> Result<T, String> {
    let deserializer: StrDeserializer<'de, ValueError> = name.into_deserializer();
    T::deserialize(deserializer).map_err(|e| e.to_string())
}

/// An allocation by its name, for `--allocation`.
pub fn parse_allocation(name: &str) -> Result<Allocator, String> {
    by_name(name)
}

/// An inner loop by its name, for `--inner-loop`.
pub fn parse_inner_loop(name: &str) -> Result<InnerLoop, String> {
    by_name(name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct File {
        #[serde(default)]
        fcc: FccArchitecture,
    }

    fn parse(text: &str) -> Result<FccArchitecture, String> {
        toml::from_str::<File>(text)
            .map(|f| f.fcc)
            .map_err(|e| e.to_string())
    }

    #[test]
    fn the_table_names_an_architecture_and_absent_is_todays() {
        assert_eq!(parse(""), Ok(FccArchitecture::default()));
        assert_eq!(
            parse("[fcc]\nallocation = \"wls\"\n"),
            Ok(FccArchitecture {
                allocation: Allocator::Wls,
                ..FccArchitecture::default()
            })
        );
        let default = FccArchitecture::default();
        assert!(default.is_default());
        assert_eq!(default.label(), "redistributed+ndi");
        let mut config = FccConfig::default();
        parse("[fcc]\nallocation = \"wls\"")
            .unwrap_or_default()
            .apply(&mut config);
        assert_eq!(config.allocation, Allocator::Wls);
        let direct =
            parse("[fcc]\ninner_loop = \"direct\"\nautothrottle = false").unwrap_or_default();
        assert_eq!(direct.label(), "direct");
        direct.apply(&mut config);
        assert_eq!(
            (config.inner_loop, config.autothrottle),
            (InnerLoop::Direct, false)
        );
        let manual = parse("[fcc]\nautothrottle = false").unwrap_or_default();
        assert_eq!(manual.label(), "redistributed+ndi+manual-thrust");
    }

    #[test]
    fn unknown_keys_and_names_are_errors_that_list_the_accepted_ones() {
        let Err(e) = parse("[fcc]\nalocation = \"wls\"\n") else {
            panic!("accepted a misspelt key");
        };
        assert!(e.contains("unknown field `alocation`"), "{e}");
        assert!(
            e.contains("expected one of `allocation`, `inner_loop`, `autothrottle`"),
            "{e}"
        );
        let Err(e) = parse("[fcc]\nallocation = \"qp\"\n") else {
            panic!("accepted an unknown allocation");
        };
        assert!(e.contains("unknown variant `qp`"), "{e}");
        assert!(e.contains("redistributed") && e.contains("wls"), "{e}");
        assert_eq!(parse_allocation("wls"), Ok(Allocator::Wls));
        assert!(parse_inner_loop("pid").is_err_and(|e| e.contains("`ndi`")));
    }
}
