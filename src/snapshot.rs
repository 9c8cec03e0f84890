//! Saving a run and continuing it later: the snapshot file (configuration,
//! world, learned tables, statistics and step count as JSON). A loaded
//! snapshot is checked ([`Simulation::check`]) before it may run, so a
//! hand-edited file is refused with the field at fault, never a panic.

use serde::{Deserialize, Serialize};

use crate::error::{ConfigError, from_json_at};
use crate::sim::Simulation;

pub const SNAPSHOT_FORMAT: &str = "nestedq-snapshot";
pub const SNAPSHOT_VERSION: u32 = 1;
/// Largest snapshot accepted: the tables of the largest world the nested
/// learner takes (144 cells, [`crate::config::MAX_TABLE_BYTES`]) fit within
/// it with every entry a full-length number. An 8 × 8 run with the
/// recommended learner, whose Q values start at a non-zero value, writes
/// about 74 MB, `four-rooms` about 430 MB.
pub const MAX_SNAPSHOT_BYTES: usize = 1536 * 1024 * 1024;

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Snapshot {
    pub format: String,
    pub version: u32,
    pub simulation: Simulation,
    /// The flat learner run beside it ("compare with flat"), if any.
    #[serde(default)]
    pub flat: Option<Simulation>,
}

impl Snapshot {
    pub fn new(simulation: Simulation, flat: Option<Simulation>) -> Snapshot {
        Snapshot { format: SNAPSHOT_FORMAT.into(), version: SNAPSHOT_VERSION, simulation, flat }
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("a snapshot always serialises")
    }

    /// Parses and checks a snapshot. Errors name the field at fault.
    pub fn from_json(text: &str) -> Result<Snapshot, ConfigError> {
        let snap: Snapshot = from_json_at("snapshot", text, MAX_SNAPSHOT_BYTES)?;
        if snap.format != SNAPSHOT_FORMAT {
            return Err(ConfigError::new(
                "snapshot.format",
                format!("expected \"{SNAPSHOT_FORMAT}\", got \"{}\"", preview(&snap.format)),
            ));
        }
        if snap.version != SNAPSHOT_VERSION {
            return Err(ConfigError::new(
                "snapshot.version",
                format!("this build reads version {SNAPSHOT_VERSION}, got {}", snap.version),
            ));
        }
        let prefix = |field: &str, e: ConfigError| ConfigError::new(format!("snapshot.{field}.{}", e.field), e.message);
        snap.simulation.check().map_err(|e| prefix("simulation", e))?;
        if let Some(f) = &snap.flat {
            f.check().map_err(|e| prefix("flat", e))?;
        }
        Ok(snap)
    }
}

fn preview(s: &str) -> String {
    s.chars().take(40).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets;

    fn short(name: &str, steps: u64) -> Simulation {
        let mut c = presets::preset(name).unwrap();
        c.seed = 5;
        let mut sim = Simulation::new(&c).unwrap();
        sim.run(steps);
        sim
    }

    #[test]
    fn a_snapshot_continues_exactly_as_the_uninterrupted_run() {
        for name in ["eq16", "transfer"] {
            let mut a = short(name, 30_000);
            let text = Snapshot::new(a.clone(), None).to_json();
            let mut b = Snapshot::from_json(&text).unwrap().simulation;
            a.run(20_000);
            b.run(20_000);
            assert_eq!(a.checksum(), b.checksum(), "{name}");
        }
    }

    #[test]
    fn tampered_snapshots_are_refused_with_the_field() {
        let text = Snapshot::new(short("eq16", 5_000), None).to_json();
        let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
        type Tamper = Box<dyn Fn(&mut serde_json::Value)>;
        let cases: Vec<(&str, Tamper)> = vec![
            ("snapshot.format", Box::new(|v| v["format"] = "other".into())),
            ("snapshot.version", Box::new(|v| v["version"] = 2.into())),
            ("snapshot.simulation.world.position", Box::new(|v| v["simulation"]["world"]["position"] = 99.into())),
            (
                "snapshot.simulation.learner.tables.b",
                Box::new(|v| {
                    v["simulation"]["learner"]["Nested"]["tables"]["b"].as_array_mut().unwrap().pop();
                }),
            ),
            ("snapshot.simulation.learner", Box::new(|v| v["simulation"]["config"]["learner"]["eta_q"] = 0.5.into())),
            ("snapshot.simulation.phase", Box::new(|v| v["simulation"]["phase"] = 3.into())),
        ];
        for (field, tamper) in cases {
            let mut t = v.clone();
            tamper(&mut t);
            let e = Snapshot::from_json(&t.to_string()).unwrap_err();
            assert!(e.field.starts_with(field), "{field}: got {e}");
        }
        v["simulation"]["learner"]["Nested"]["tables"]["recency"]["last"][0] = 1e300.into();
        assert!(Snapshot::from_json(&v.to_string()).is_err());
    }
}
