//! 100,000 mutated scenario files: none makes the loader panic, and every refusal names the
//! file and a field or a line.
//!
//! The files are the repository's own (`scenarios/`, `tests/golden/`) with one to three
//! mutations each: a character flipped, a line dropped or duplicated, a number replaced by
//! nan, inf, a huge or a negative value, a key misspelt. The mutations come from a fixed seed,
//! so the test is the same on every run; a failure prints the file that failed.

use ftc_scenario::Scenario;

const BASES: [&str; 4] = [
    include_str!("../../scenarios/fig7-stuck-aileron.toml"),
    include_str!("../../scenarios/viz-cruise.toml"),
    include_str!("../../tests/golden/approach-runaway-biased-gyro.toml"),
    include_str!("../../tests/golden/cruise-oscillation-flameout-gust.toml"),
];

/// 100,000 in release (CI's `cargo test --workspace --release`: about 4 s); a tenth in a debug
/// build, where the same would take a minute and a half.
const FILES: usize = if cfg!(debug_assertions) {
    10_000
} else {
    100_000
};
const ORIGIN: &str = "mutated.toml";

/// Every key and table a scenario may hold: a refusal that names one of them names its field.
const FIELDS: &[&str] = &[
    "name",
    "seed",
    "duration_s",
    "max_duration_s",
    "fcc_rate_hz",
    "plant_rate_hz",
    "fdd",
    "initial",
    "altitude_m",
    "airspeed_mps",
    "heading_deg",
    "weight_kg",
    "flaps_deg",
    "environment",
    "turbulence",
    "wind_ned_mps",
    "temperature_offset_k",
    "gusts",
    "t_start_s",
    "half_length_m",
    "amplitude_mps",
    "mission",
    "t_s",
    "manual_lateral",
    "manual_longitudinal",
    "pilot",
    "t_end_s",
    "stick_roll",
    "stick_pitch",
    "pedals",
    "actuator_fault",
    "sensor_fault",
    "input",
    "sensor",
    "kind",
    "position",
    "rate",
    "factor",
    "mode",
    "amplitude",
    "frequency_hz",
    "t_on_s",
    "t_off_s",
    "bias",
    "uncertainty",
];

const NUMBERS: [&str; 10] = [
    "nan",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "-1.0",
    "0",
    "1e9",
    "-0.0",
    "99999999999999999999",
];

const CHARACTERS: &[u8] = b"[]{}=\"#.,-+_ \n0123456789aeinfx";

/// SplitMix64: a small, fixed generator, so every run mutates the same way.
struct Mutator(u64);

impl Mutator {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }

    fn mutate(&mut self, text: &str) -> String {
        let mut lines: Vec<String> = text.lines().map(String::from).collect();
        let line = self.below(lines.len());
        match self.below(5) {
            0 => {
                // One character replaced (ASCII files: bytes are characters).
                let chars = &mut lines[line];
                if !chars.is_empty() {
                    let at = self.below(chars.len());
                    let with = CHARACTERS[self.below(CHARACTERS.len())] as char;
                    chars.replace_range(at..=at, &with.to_string());
                }
            }
            1 => {
                lines.remove(line);
            }
            2 => {
                let copy = lines[line].clone();
                lines.insert(line, copy);
            }
            3 => {
                // A number (the value after `=`, or an array element) replaced.
                let number = NUMBERS[self.below(NUMBERS.len())];
                let text = &mut lines[line];
                if let Some(start) = text.find(|c: char| c.is_ascii_digit()) {
                    let end = text[start..]
                        .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == 'e'))
                        .map_or(text.len(), |k| start + k);
                    text.replace_range(start..end, number);
                }
            }
            _ => {
                // A key misspelt: a letter doubled.
                let text = &mut lines[line];
                if let Some(eq) = text.find(" =") {
                    if eq > 1 {
                        let at = self.below(eq);
                        let letter = text[at..=at].to_string();
                        text.insert_str(at, &letter);
                    }
                }
            }
        }
        lines.join("\n") + "\n"
    }
}

/// Whether `message` holds `field` as a word of its own (not inside a longer key).
fn has_word(message: &str, field: &str) -> bool {
    let is_key = |c: char| c.is_ascii_alphanumeric() || c == '_';
    message.match_indices(field).any(|(at, _)| {
        let before = message[..at].chars().next_back();
        let after = message[at + field.len()..].chars().next();
        !before.is_some_and(is_key) && !after.is_some_and(is_key)
    })
}

fn names_a_field_or_line(message: &str) -> bool {
    let line = message.contains("line ")
        && message
            .split("line ")
            .skip(1)
            .any(|rest| rest.starts_with(|c: char| c.is_ascii_digit()));
    line || FIELDS.iter().any(|field| has_word(message, field))
}

#[test]
fn a_hundred_thousand_mutated_scenario_files_are_read_or_refused_by_name() {
    let mut mutator = Mutator(20);
    let (mut refused, mut read) = (0usize, 0usize);
    for k in 0..FILES {
        let mut text = BASES[k % BASES.len()].to_string();
        for _ in 0..=mutator.below(3) {
            text = mutator.mutate(&text);
        }
        let outcome = std::panic::catch_unwind(|| Scenario::parse(&text, ORIGIN));
        match outcome {
            Err(_) => panic!("file {k} made the loader panic:\n{text}"),
            Ok(Ok(_)) => read += 1,
            Ok(Err(error)) => {
                refused += 1;
                let message = error.to_string();
                assert!(
                    message.starts_with(&format!("{ORIGIN}: ")),
                    "file {k}: the refusal does not name the file: {message}\n{text}"
                );
                assert!(
                    names_a_field_or_line(&message),
                    "file {k}: the refusal names no field or line: {message}\n{text}"
                );
            }
        }
    }
    // Both outcomes are exercised: the mutations are neither all harmless nor all fatal.
    assert!(
        refused > FILES / 10 && read > FILES / 10,
        "{refused} refused, {read} read"
    );
}

#[test]
fn every_file_of_the_repository_still_reads() {
    for (k, text) in BASES.iter().enumerate() {
        Scenario::parse(text, ORIGIN).unwrap_or_else(|e| panic!("file {k}: {e}"));
    }
}
