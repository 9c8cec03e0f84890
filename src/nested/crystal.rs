//! Crystallisation (paper §4: skills "limit and eventually cease the
//! exploration component of the skill, once exploration begins to prove
//! fruitless … Should changes or malfunctions occur, the exploration
//! component would be reactivated"): each skill's κ is scaled by a factor
//! that fades while its returns stop improving and goes back to one when they
//! drop. The rule is [`crate::config::Crystallise`]'s. The same scale
//! settles the skill's learning rate when `learner.eta_q_crystallised` is
//! below 1 (`learn_q` in step.rs, Eq. 12).

use std::collections::VecDeque;

use serde::{Deserialize, Serialize};

use crate::config::Crystallise;

/// A skill whose scale is at or below this explores at most 5 % of κ: the
/// page and the log call it crystallised.
pub const CRYSTALLISED: f64 = 0.05;
/// Events kept in the log (the newest).
pub const LOG_LEN: usize = 64;

/// What happened to a skill's exploration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EventKind {
    /// Its scale fell to [`CRYSTALLISED`] or below.
    Crystallised,
    /// A drop in its returns re-opened it (scale 1).
    Reopened,
}

/// One entry of the log.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Event {
    /// Primitive steps taken when it happened.
    pub step: u64,
    /// Skill number (0 = Q5).
    pub skill: u32,
    pub kind: EventKind,
}

/// Per skill: the exploration scale and the running window it is judged on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Crystal {
    /// The factor on κ, in [0, 1].
    pub scale: Vec<f64>,
    /// Returns in the current window, their sum and sum of squares.
    count: Vec<u32>,
    sum: Vec<f64>,
    sum_sq: Vec<f64>,
    /// The previous window's mean return and squared standard error
    /// (`None` before the first window ends).
    prev: Vec<Option<(f64, f64)>>,
    /// How often each skill's exploration re-opened.
    pub reopened: Vec<u64>,
    /// The newest [`LOG_LEN`] events, oldest first.
    pub log: VecDeque<Event>,
}

impl Crystal {
    pub fn new(skills: usize) -> Crystal {
        Crystal {
            scale: vec![1.0; skills],
            count: vec![0; skills],
            sum: vec![0.0; skills],
            sum_sq: vec![0.0; skills],
            prev: vec![None; skills],
            reopened: vec![0; skills],
            log: VecDeque::new(),
        }
    }

    /// Notes one return `r` (the skill's r_LOW to its chooser, Eq. 9) of
    /// skill `skill` at step `step`. Returns true when the skill's
    /// exploration re-opened, so the caller restarts its recency counts.
    pub fn record(&mut self, skill: usize, r: f64, step: u64, rule: &Crystallise) -> bool {
        self.count[skill] += 1;
        self.sum[skill] += r;
        self.sum_sq[skill] += r * r;
        if self.count[skill] < rule.window { false } else { self.judge(skill, step, rule) }
    }

    /// Ends `skill`'s window: compares its mean with the previous window's
    /// in standard errors of the difference, and fades, keeps or re-opens.
    fn judge(&mut self, skill: usize, step: u64, rule: &Crystallise) -> bool {
        let n = self.count[skill] as f64;
        let mean = self.sum[skill] / n;
        // The squared standard error of this window's mean.
        let var = (self.sum_sq[skill] / n - mean * mean).max(0.0) / n;
        let mut reopened = false;
        if let Some((prev, prev_var)) = self.prev[skill] {
            let se = (var + prev_var).sqrt();
            let before = self.scale[skill];
            if mean < prev - rule.reopen * se {
                reopened = before < 1.0;
                self.scale[skill] = 1.0;
            } else if mean <= prev + rule.improve * se {
                self.scale[skill] *= rule.fade;
            }
            let kind = if reopened {
                self.reopened[skill] += 1;
                Some(EventKind::Reopened)
            } else if before > CRYSTALLISED && self.scale[skill] <= CRYSTALLISED {
                Some(EventKind::Crystallised)
            } else {
                None
            };
            if let Some(kind) = kind {
                if self.log.len() == LOG_LEN {
                    self.log.pop_front();
                }
                self.log.push_back(Event { step, skill: skill as u32, kind });
            }
        }
        self.prev[skill] = Some((mean, var));
        self.count[skill] = 0;
        self.sum[skill] = 0.0;
        self.sum_sq[skill] = 0.0;
        reopened
    }

    /// Checks state loaded from a snapshot: one entry per skill, scales in
    /// [0, 1], counts within a window, finite sums, a bounded ordered log.
    pub(crate) fn check(
        &self,
        field: &str,
        skills: usize,
        rule: &Crystallise,
        steps: u64,
    ) -> Result<(), crate::ConfigError> {
        use crate::error::{ConfigError, check_count, check_finite, check_int, check_len, check_range};
        for (name, len) in [
            ("scale", self.scale.len()),
            ("count", self.count.len()),
            ("sum", self.sum.len()),
            ("sum_sq", self.sum_sq.len()),
            ("prev", self.prev.len()),
            ("reopened", self.reopened.len()),
        ] {
            check_len(&format!("{field}.{name}"), len, skills)?;
        }
        for (s, &v) in self.scale.iter().enumerate() {
            check_range(&format!("{field}.scale[{s}]"), v, 0.0, 1.0)?;
        }
        for (s, &c) in self.count.iter().enumerate() {
            check_int(&format!("{field}.count[{s}]"), c, 0, rule.window - 1)?;
        }
        check_finite(&format!("{field}.sum"), &self.sum)?;
        check_finite(&format!("{field}.sum_sq"), &self.sum_sq)?;
        let prev: Vec<f64> = self.prev.iter().flatten().flat_map(|&(m, v)| [m, v]).collect();
        check_finite(&format!("{field}.prev"), &prev)?;
        check_count(&format!("{field}.log"), self.log.len(), 0, LOG_LEN, "events")?;
        let mut last = 0;
        for (i, e) in self.log.iter().enumerate() {
            check_int(&format!("{field}.log[{i}].skill"), e.skill as usize, 0, skills - 1)?;
            if e.step < last || e.step > steps {
                return Err(ConfigError::new(
                    format!("{field}.log[{i}].step"),
                    "events must be in order, up to the step count",
                ));
            }
            last = e.step;
        }
        Ok(())
    }

    /// Starts a new window for every skill (the rule changed), keeping the
    /// scales and the previous windows' means.
    pub fn new_windows(&mut self) {
        self.count.fill(0);
        self.sum.fill(0.0);
        self.sum_sq.fill(0.0);
    }

    /// Whether skill `skill` is crystallised now.
    pub fn crystallised(&self, skill: usize) -> bool {
        self.scale[skill] <= CRYSTALLISED
    }

    /// The factor c + (1 − c)·scale that a crystallising skill puts on what
    /// it settles (its η_Q, `eta_q_crystallised`; its w_B·B,
    /// `bottom_up_weight_crystallised`): 1 while it explores in full, c once
    /// frozen, and exactly 1 whatever the scale when c = 1.
    pub fn settled(&self, skill: usize, c: f64) -> f64 {
        c + (1.0 - c) * self.scale[skill]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const RULE: Crystallise = Crystallise { window: 4, improve: 1.0, reopen: 4.0, fade: 0.5 };

    /// Feeds one window of returns `rs` to skill 0.
    fn window(c: &mut Crystal, rs: [f64; 4], step: u64) -> bool {
        rs.iter().fold(false, |re, &r| c.record(0, r, step, &RULE) | re)
    }

    #[test]
    fn returns_that_stop_improving_fade_the_scale_once_per_window() {
        let mut c = Crystal::new(2);
        window(&mut c, [-5.0, -6.0, -5.0, -6.0], 10);
        assert_eq!(c.scale[0], 1.0, "the first window has nothing to compare with");
        window(&mut c, [-5.0, -6.0, -5.0, -6.0], 20);
        assert_eq!(c.scale[0], 0.5);
        window(&mut c, [-6.0, -5.0, -6.0, -5.0], 30);
        assert_eq!(c.scale[0], 0.25);
        assert_eq!(c.scale[1], 1.0, "another skill is untouched");
    }

    #[test]
    fn returns_still_improving_keep_the_scale() {
        let mut c = Crystal::new(1);
        for (k, m) in [-20.0, -15.0, -10.0, -5.0].into_iter().enumerate() {
            window(&mut c, [m - 0.5, m + 0.5, m - 0.5, m + 0.5], k as u64);
        }
        assert_eq!(c.scale[0], 1.0);
    }

    #[test]
    fn a_drop_re_opens_a_crystallised_skill_and_both_are_logged() {
        let mut c = Crystal::new(1);
        let flat = [-5.0, -5.5, -5.0, -5.5];
        let mut step = 0;
        while !c.crystallised(0) {
            step += 100;
            assert!(!window(&mut c, flat, step), "re-opened while flat");
        }
        assert_eq!(c.log.back().map(|e| e.kind), Some(EventKind::Crystallised));
        assert!(window(&mut c, [-30.0, -31.0, -30.0, -31.0], step + 100), "the drop did not re-open");
        assert_eq!(c.scale[0], 1.0);
        assert_eq!(c.reopened[0], 1);
        let last = c.log.back().unwrap();
        assert_eq!((last.kind, last.step, last.skill), (EventKind::Reopened, step + 100, 0));
    }

    #[test]
    fn a_small_drop_within_the_noise_does_not_re_open() {
        let mut c = Crystal::new(1);
        window(&mut c, [-5.0, -7.0, -5.0, -7.0], 1);
        window(&mut c, [-5.0, -7.0, -5.0, -7.0], 2);
        assert_eq!(c.scale[0], 0.5);
        // Mean −6.5 against −6: s = √(0.25 + 0.25) ≈ 0.71, a drop of 0.7 s.
        assert!(!window(&mut c, [-6.0, -7.0, -6.0, -7.0], 3));
        assert_eq!(c.scale[0], 0.25);
    }

    #[test]
    fn the_log_keeps_only_the_newest_events() {
        let mut c = Crystal::new(1);
        let mut step = 0;
        for _ in 0..LOG_LEN + 10 {
            while !c.crystallised(0) {
                step += 1;
                window(&mut c, [-5.0, -5.5, -5.0, -5.5], step);
            }
            step += 1;
            window(&mut c, [-50.0, -51.0, -50.0, -51.0], step);
            step += 1;
            window(&mut c, [-5.0, -5.5, -5.0, -5.5], step);
        }
        assert_eq!(c.log.len(), LOG_LEN);
        assert!(c.log.iter().zip(c.log.iter().skip(1)).all(|(a, b)| a.step <= b.step));
        assert_eq!(c.reopened[0] as usize, LOG_LEN + 10);
    }
}
