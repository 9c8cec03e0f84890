//! Stratification (paper §4: "skills becoming stratified from the actuators
//! upward, freeing limited computation resources for discovering and
//! learning yet higher skills"): a skill is a choice for other skills only
//! once it is mastered, judged online from its own returns; the top level may
//! always choose it, so a skill not mastered yet still runs and learns. The
//! rule is [`crate::config::Stratify`]'s.

use serde::{Deserialize, Serialize};

use crate::choices::PRIMITIVES;
use crate::config::Stratify;
use crate::mask::Mask;

/// Per skill, the running window; and which skills are locked (not mastered).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Strata {
    /// Returns in the current window, and how many reached the feature.
    count: Vec<u32>,
    reached: Vec<u32>,
    /// Bit u set when skill choice u is not mastered: open to the top level only.
    pub locked: Mask,
}

impl Strata {
    /// Every skill locked: none is mastered before it has been tried.
    pub fn new(skills: usize) -> Strata {
        let all = (0..skills).map(|s| PRIMITIVES + s).collect();
        Strata { count: vec![0; skills], reached: vec![0; skills], locked: all }
    }

    /// Notes one return of skill number `skill` that ended by its own rule,
    /// `reached` when its feature held. Returns true when its lock changed.
    pub fn record(&mut self, skill: usize, reached: bool, rule: &Stratify) -> bool {
        self.count[skill] += 1;
        self.reached[skill] += reached as u32;
        if self.count[skill] < rule.window {
            return false;
        }
        let rate = self.reached[skill] as f64 / self.count[skill] as f64;
        self.count[skill] = 0;
        self.reached[skill] = 0;
        let u = PRIMITIVES + skill;
        let was = self.locked.has(u);
        let locked = if was { rate < rule.reach } else { rate < rule.keep };
        if locked {
            self.locked.insert(u)
        } else {
            self.locked.remove(u)
        }
        locked != was
    }

    /// Whether skill number `skill` is mastered.
    pub fn mastered(&self, skill: usize) -> bool {
        !self.locked.has(PRIMITIVES + skill)
    }

    /// Starts a new window for every skill (the rule changed), keeping the locks.
    pub fn new_windows(&mut self) {
        self.count.fill(0);
        self.reached.fill(0);
    }

    /// Checks state loaded from a snapshot.
    pub(crate) fn check(
        &self,
        field: &str,
        skills_mask: Mask,
        skills: usize,
        rule: &Stratify,
    ) -> Result<(), crate::ConfigError> {
        use crate::error::{ConfigError, check_int, check_len};
        check_len(&format!("{field}.count"), self.count.len(), skills)?;
        check_len(&format!("{field}.reached"), self.reached.len(), skills)?;
        for s in 0..skills {
            check_int(&format!("{field}.count[{s}]"), self.count[s], 0, rule.window - 1)?;
            check_int(&format!("{field}.reached[{s}]"), self.reached[s], 0, self.count[s])?;
        }
        if !(self.locked & !skills_mask).is_empty() {
            return Err(ConfigError::new(format!("{field}.locked"), "names a choice that is not a skill"));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_skill_is_mastered_after_a_window_that_reaches_and_locked_again_below_keep() {
        let rule = Stratify { window: 4, reach: 0.75, keep: 0.5 };
        let mut s = Strata::new(2);
        assert!(!s.mastered(0) && !s.mastered(1));
        // 2 of 4: below reach, stays locked.
        for r in [true, false, true, false] {
            assert!(!s.record(0, r, &rule));
        }
        assert!(!s.mastered(0));
        // 3 of 4 = reach: mastered.
        let changed: Vec<bool> = [true, true, false, true].iter().map(|&r| s.record(0, r, &rule)).collect();
        assert_eq!(changed, [false, false, false, true]);
        assert!(s.mastered(0) && !s.mastered(1));
        // 2 of 4 = keep: stays mastered (hysteresis); 1 of 4: locked again.
        for r in [true, true, false, false] {
            s.record(0, r, &rule);
        }
        assert!(s.mastered(0));
        for r in [true, false, false, false] {
            s.record(0, r, &rule);
        }
        assert!(!s.mastered(0));
    }
}
