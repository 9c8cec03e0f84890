//! The claims of docs/DESIGN.md §4, each defined once: the table [`CLAIMS`] gives every
//! claim its check on the per-seed records, its required pass rate, the paper's
//! words and what is measured beside it; `tests/claims.rs` asserts these rows
//! and `nestedq reproduce` prints them. Above the table are the helpers the
//! checks read a run with, in the paper's own numbering (Q9 find blue panel,
//! Q10 find green panel, Q11 position 0, Q25 position 14), which only make
//! sense in its world.

use serde::Serialize;

use super::aggregate::spread_text;
use super::runs::{Eq16Record, FlatRecord, Results, RoutesRecord, ScratchRecord, TransferRecord};
use crate::choices::{self, Choice, PRIMITIVES};
use crate::config::Setting;
use crate::history::Point;
use crate::shapes::{TRACES_PER_SEED, exact_count, functional_count, optimal_steps};
use crate::sim::Simulation;
use crate::stats::Stats;
use crate::summary::RunSummary;
use crate::world::Light;

// ---------------------------------------------------------------------------
// The paper's choice numbers, and reading one run: trace shapes (Tables 1–4,
// in crate::shapes), mastery (Figs. 5–6), routes (Fig. 9).

pub use crate::choices::{FIND_BLUE, FIND_GREEN, NO_LIGHT, POSITION_0, POSITION_4, POSITION_9, POSITION_14};

/// When a choice was mastered, from its performance curve (Figs. 5–6): the
/// first step from which the mean performance over the next `WINDOW` buckets
/// has covered three quarters of the way from its first level (the first
/// `WINDOW` buckets) to its final level (the last tenth of the curve).
/// Scale-free, so skills of different path lengths compare fairly. `None` if
/// it never performed or never improved.
pub fn mastery_step(curve: &[Point]) -> Option<u64> {
    const WINDOW: usize = 8;
    let mean = |ps: &[Point]| {
        let (n, s) = ps.iter().fold((0u64, 0.0), |(n, s), p| (n + p.count, s + p.mean.unwrap_or(0.0) * p.count as f64));
        (n > 0).then(|| s / n as f64)
    };
    if curve.len() < 2 * WINDOW {
        return None;
    }
    let first = mean(&curve[..WINDOW])?;
    let fin = mean(&curve[curve.len() - curve.len() / 10..])?;
    if fin <= first {
        return None;
    }
    (0..curve.len() - WINDOW)
        .find(|&i| mean(&curve[i..i + WINDOW]).is_some_and(|m| (m - first) >= 0.75 * (fin - first)))
        .map(|i| curve[i].start)
}

/// When Q11, Q25, Q9 and Q10 were mastered ([`mastery_step`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Mastery {
    pub q11: Option<u64>,
    pub q25: Option<u64>,
    pub q9: Option<u64>,
    pub q10: Option<u64>,
}

impl Mastery {
    /// The skills claim 2 orders, in the order of [`Mastery::steps`].
    pub const SKILLS: [Choice; 4] = [POSITION_0, POSITION_14, FIND_BLUE, FIND_GREEN];

    /// The mastery step of each of [`Mastery::SKILLS`], by any measure `at`.
    pub fn by(at: impl Fn(Choice) -> Option<u64>) -> Mastery {
        Mastery { q11: at(POSITION_0), q25: at(POSITION_14), q9: at(FIND_BLUE), q10: at(FIND_GREEN) }
    }

    /// By [`mastery_step`] on the run's performance curves.
    pub fn of(stats: &Stats) -> Mastery {
        Mastery::by(|u| mastery_step(&stats.history.curve(u, stats.steps)))
    }

    /// The mastery steps of [`Mastery::SKILLS`], in that order.
    pub fn steps(&self) -> [Option<u64>; 4] {
        [self.q11, self.q25, self.q9, self.q10]
    }

    /// Claim 2: both spatial skills mastered no later than either find-panel
    /// skill (all four must have been mastered at all).
    pub fn spatial_first(&self) -> bool {
        match (self.q11, self.q25, self.q9, self.q10) {
            (Some(a), Some(b), Some(c), Some(d)) => a.max(b) <= c.min(d),
            _ => false,
        }
    }
}

/// Claim 7 (§3.2, Fig. 9): whether Q15 (from 14, under the blue light that
/// cues it) or Q25 (from 4, under green) calls Q20 — the cell between 4 and
/// 14 — and then needs a single further step of its own, in a `routes` run.
pub fn routes_built_on_9(sim: &Simulation) -> bool {
    let Some(n) = sim.nested() else { return false };
    let w = sim.world();
    let light = |l| w.config().light_index(l).unwrap_or(0);
    [(POSITION_4, 14, light(Light::Blue)), (POSITION_14, 4, light(Light::Green))].iter().any(|&(skill, from, light)| {
        let Ok(t) = crate::inspect::trace(n, w, sim.rules(), skill, 0, from, light) else { return false };
        let calls = t.second_level();
        t.reached && calls.first() == Some(&POSITION_9) && calls.len() == 2 && choices::is_primitive(calls[1])
    })
}

// ---------------------------------------------------------------------------
// The per-run checks the table counts.

/// Claim 1: every primitive (Q0–Q4) was invoked and returned exactly −1.0
/// every time (Fig. 5).
pub fn primitives_perform_minus_one(stats: &Stats) -> bool {
    (0..PRIMITIVES).all(|u| {
        stats.invocations[u] > 0
            && stats.performance_sum[u] == -(stats.invocations[u] as f64)
            && stats.history.curve(u, stats.steps).iter().all(|p| p.mean.is_none_or(|m| m == -1.0))
    })
}

/// Claim 4 (Fig. 7): in the start state the largest bottom-up response the
/// top level may choose is Q9's (≈ +2) under blue and Q10's (≈ +4) under green.
pub fn bottom_up_peaks(s: &RunSummary) -> bool {
    let Some(bu) = &s.bottom_up else { return false };
    let blue = bu.blue.argmax == FIND_BLUE && (bu.blue.values[FIND_BLUE] - 2.0).abs() < 0.3;
    let green = bu.green.argmax == FIND_GREEN && (bu.green.values[FIND_GREEN] - 4.0).abs() < 0.5;
    blue && green
}

/// Claim 5: Q5 (no light) was tried but never achieved.
pub fn no_light_never_achieved(s: &RunSummary) -> bool {
    s.choices[NO_LIGHT].successes == 0 && s.choices[NO_LIGHT].invocations > 0
}

/// The greedy reward below which the flat baseline "does not get there".
pub const FLAT_FAILS_BELOW: f64 = -0.8;

/// Claim 6, nested half: the greedy reward per step is near the optimum
/// ([`crate::optimum::near_optimal`]: within 0.05 of −0.2 for `eq16`, −0.2
/// taken when the optimum is not known).
pub fn near_optimum(s: &RunSummary) -> bool {
    crate::optimum::near_optimal(s.greedy_reward_per_step, s.optimum_reward_per_step.unwrap_or(-0.2))
}

/// Claim 6, flat half: the flat learner's greedy reward stays below
/// [`FLAT_FAILS_BELOW`].
pub fn flat_fails(f: &RunSummary) -> bool {
    f.greedy_reward_per_step < FLAT_FAILS_BELOW
}

/// Claim 8, second half: every trace of Q9 reaches the blue panel optimally
/// (2 steps when it is at 0, 8 when at 14).
pub fn finds_blue_optimally(s: &RunSummary) -> bool {
    let mut q9 = s.traces.iter().flatten().filter(|t| t.top == FIND_BLUE).peekable();
    q9.peek().is_some() && q9.all(|t| t.reached && t.steps == optimal_steps(t))
}

// ---------------------------------------------------------------------------
// The table.

/// A required pass rate: at least `num/den` of the seeds (rounded up), and
/// at least one seed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Need {
    pub num: usize,
    pub den: usize,
}

impl Need {
    /// How many of `n` must pass.
    pub fn of(self, n: usize) -> usize {
        (self.num * n).div_ceil(self.den).max(1)
    }
}

/// What a claim counts, and its check on one seed's records.
#[derive(Debug, Clone, Copy)]
pub enum Check {
    /// One pass per `eq16` seed.
    Eq16(fn(&Eq16Record) -> bool),
    /// Passing traces of each `eq16` seed, out of [`TRACES_PER_SEED`].
    Traces(fn(&Eq16Record) -> usize),
    /// One pass per flat seed.
    Flat(fn(&FlatRecord) -> bool),
    /// One pass per `routes` seed.
    Routes(fn(&RoutesRecord) -> bool),
    /// One pass per transfer seed.
    Transfer(fn(&TransferRecord) -> bool),
    /// One pass per transfer seed, against the scratch run of the same seed
    /// (a seed without one fails).
    TransferVsScratch(fn(&TransferRecord, &ScratchRecord) -> bool),
}

impl Check {
    /// Per seed of the records the check counts: `(seed, passed, out of)`.
    pub fn per_seed(&self, r: &Results) -> Vec<(u64, usize, usize)> {
        let one = |seed, ok: bool| (seed, ok as usize, 1);
        match *self {
            Check::Eq16(f) => r.eq16.iter().map(|x| one(x.seed, f(x))).collect(),
            Check::Traces(f) => r.eq16.iter().map(|x| (x.seed, f(x), TRACES_PER_SEED)).collect(),
            Check::Flat(f) => r.flat.iter().map(|x| one(x.seed, f(x))).collect(),
            Check::Routes(f) => r.routes.iter().map(|x| one(x.seed, f(x))).collect(),
            Check::Transfer(f) => r.transfer.iter().map(|x| one(x.seed, f(x))).collect(),
            Check::TransferVsScratch(f) => {
                r.transfer.iter().map(|t| one(t.seed, r.scratch.iter().any(|s| s.seed == t.seed && f(t, s)))).collect()
            }
        }
    }

    /// `(passed, total)` over every seed.
    pub fn count(&self, r: &Results) -> (usize, usize) {
        self.per_seed(r).iter().fold((0, 0), |(p, t), &(_, passed, of)| (p + passed, t + of))
    }
}

/// One claim of docs/DESIGN.md §4 (or one of its parts): a row of the report's table
/// and one assertion of `tests/claims.rs`.
#[derive(Debug, Clone, Copy)]
pub struct Claim {
    /// The claim's number in docs/DESIGN.md §4.
    pub number: u8,
    /// What is checked, in a line.
    pub check: &'static str,
    /// The paper's words.
    pub paper: &'static str,
    /// The required pass rate.
    pub need: Need,
    /// The check on the per-seed records.
    pub pass: Check,
    /// What is measured besides the pass count, as the report prints it.
    pub measured: fn(&Results) -> String,
    /// Why this is a claim about the paper's algorithm alone, if it is:
    /// under another learner setting its row is printed with this reason,
    /// not asserted ([`ClaimRow::not_asserted`]).
    pub paper_only: Option<&'static str>,
}

impl Claim {
    /// This claim as measured in `r`, trained under `setting`.
    pub fn row(&self, r: &Results, setting: Setting) -> ClaimRow {
        let (passed, total) = self.pass.count(r);
        ClaimRow {
            not_asserted: self.paper_only.filter(|_| setting != Setting::PAPER_LITERAL),
            claim: self.number,
            check: self.check.into(),
            paper: self.paper.into(),
            measured: (self.measured)(r),
            passed,
            total,
            needed: self.need.of(total),
        }
    }
}

/// Claim 1.
pub const PRIMITIVES_MINUS_ONE: Claim = Claim {
    number: 1,
    check: "primitives (Q0–Q4) return exactly −1.0 on every invocation",
    paper: "“the primitive actions responded consistently with a performance of −1.0” (Fig. 5)",
    need: Need { num: 1, den: 1 },
    pass: Check::Eq16(|x| x.primitives_exact),
    measured: |r| {
        let means: Vec<f64> =
            r.eq16.iter().flat_map(|x| (0..PRIMITIVES).filter_map(|u| x.summary.choices[u].mean_performance)).collect();
        format!("mean performance of Q0–Q4: {}", spread_text(&means, 3))
    },
    paper_only: None,
};

/// Claim 2.
pub const SPATIAL_FIRST: Claim = Claim {
    number: 2,
    check: "Q11 and Q25 mastered no later than Q9 and Q10",
    paper: "“The first skills mastered were … Q11 and Q25”; Q9, Q10 “subsequently mastered” (Figs. 5–6)",
    need: Need { num: 8, den: 10 },
    pass: Check::Eq16(|x| x.mastery.spatial_first()),
    measured: |r| {
        let m = r.eq16.iter().map(|x| x.mastery);
        let spatial: Vec<f64> = m.clone().filter_map(|m| Some(m.q11?.max(m.q25?) as f64)).collect();
        let panels: Vec<f64> = m.clone().filter_map(|m| Some(m.q9?.min(m.q10?) as f64)).collect();
        // A skill without a mastery step leaves its seed out of the spreads:
        // say how often, so that "–" is not read as "never learned".
        let unmastered: Vec<String> = (0..Mastery::SKILLS.len())
            .filter_map(|i| {
                let n = m.clone().filter(|m| m.steps()[i].is_none()).count();
                (n > 0).then(|| format!("Q{} in {n}", Mastery::SKILLS[i]))
            })
            .collect();
        let mut text = format!(
            "mastered at step: later of Q11/Q25 {}; earlier of Q9/Q10 {}",
            spread_text(&spatial, 0),
            spread_text(&panels, 0)
        );
        if !unmastered.is_empty() {
            text += &format!(
                "; no mastery step (never invoked, or its final level no better than its first window's) for {} of {} seeds",
                unmastered.join(", "),
                r.eq16.len()
            );
        }
        text
    },
    paper_only: Some(
        "a claim about the paper's slow, optimistic learner: under a faster one the position skills reach \
         their final level inside the first window (1/32 of the run: 32,768 steps at the report's length), \
         so they have no mastery step to order",
    ),
};

/// "functional traces per seed: … of 4", the measure beside both functional checks.
fn functional_per_seed(r: &Results) -> String {
    let f: Vec<f64> = r.eq16.iter().map(|x| functional_count(&x.summary) as f64).collect();
    format!("functional traces per seed: {} of 4", spread_text(&f, 2))
}

/// Claim 3, over all traces.
pub const FUNCTIONAL_TRACES: Claim = Claim {
    number: 3,
    check: "traces of Q9/Q10 from cell 10 search optimally through sub-skills (2 steps to 0, 8 to 14, depth ≥ 3)",
    paper: "Tables 1–4",
    need: Need { num: 8, den: 10 },
    pass: Check::Traces(|x| functional_count(&x.summary)),
    measured: functional_per_seed,
    paper_only: None,
};

/// Claim 3, per seed.
pub const ALL_FOUR_FUNCTIONAL: Claim = Claim {
    number: 3,
    check: "seeds with all four traces functional",
    paper: "Tables 1–4",
    need: Need { num: 1, den: 2 },
    pass: Check::Eq16(|x| functional_count(&x.summary) == TRACES_PER_SEED),
    measured: functional_per_seed,
    paper_only: None,
};

/// Claim 3, the paper's own sub-skills.
pub const EXACT_TRACES: Claim = Claim {
    number: 3,
    check: "traces exactly the paper's (Q11 to reach 0, then Q25 to reach 14)",
    paper: "Tables 1–4",
    need: Need { num: 1, den: 4 },
    pass: Check::Traces(|x| exact_count(&x.summary)),
    measured: |r| {
        let e: Vec<f64> = r.eq16.iter().map(|x| exact_count(&x.summary) as f64).collect();
        format!("exact traces per seed: {} of 4", spread_text(&e, 2))
    },
    paper_only: None,
};

/// Claim 4.
pub const BOTTOM_UP_PEAKS: Claim = Claim {
    number: 4,
    check: "in the start state argmax B is Q9 (≈ +2) under blue and Q10 (≈ +4) under green",
    paper: "“the predominant bottom-up response for the green signal corresponded to Q10 … for the blue signal … Q9” (Fig. 7)",
    need: Need { num: 9, den: 10 },
    pass: Check::Eq16(|x| bottom_up_peaks(&x.summary)),
    measured: |r| {
        let b = |blue: bool, u: Choice| -> Vec<f64> {
            r.eq16
                .iter()
                .filter_map(|x| {
                    x.summary.bottom_up.as_ref().map(|b| if blue { b.blue.values[u] } else { b.green.values[u] })
                })
                .collect()
        };
        format!(
            "B of Q9 under blue {}; B of Q10 under green {}",
            spread_text(&b(true, FIND_BLUE), 2),
            spread_text(&b(false, FIND_GREEN), 2)
        )
    },
    paper_only: None,
};

/// Claim 5.
pub const NO_LIGHT_NEVER_ACHIEVED: Claim = Claim {
    number: 5,
    check: "Q5 (no light) invoked but never achieved",
    paper: "“Q5, find no signal light could never be learned”",
    need: Need { num: 1, den: 1 },
    pass: Check::Eq16(|x| no_light_never_achieved(&x.summary)),
    measured: |r| {
        let q5: Vec<f64> = r.eq16.iter().map(|x| x.summary.choices[NO_LIGHT].invocations as f64).collect();
        let achieved: u64 = r.eq16.iter().map(|x| x.summary.choices[NO_LIGHT].successes).sum();
        format!("Q5 invocations per seed {}; achieved {achieved} times in all", spread_text(&q5, 0))
    },
    paper_only: None,
};

/// Claim 6, nested half.
pub const NEAR_OPTIMUM: Claim = Claim {
    number: 6,
    check: "nested greedy reward per step within 0.05 of the optimum",
    paper: "the animat learns to “maximize its rewards over time” (§3.1)",
    need: Need { num: 9, den: 10 },
    pass: Check::Eq16(|x| near_optimum(&x.summary)),
    measured: |r| {
        let greedy: Vec<f64> = r.eq16.iter().map(|x| x.summary.greedy_reward_per_step).collect();
        let optimum = r.eq16.iter().find_map(|x| x.summary.optimum_reward_per_step);
        format!(
            "greedy reward per step {} (optimum {})",
            spread_text(&greedy, 3),
            optimum.map_or_else(|| "unknown".into(), |o| format!("{o:.3}"))
        )
    },
    paper_only: None,
};

/// Claim 6, flat half.
pub const FLAT_FAILS: Claim = Claim {
    number: 6,
    check: "flat Q-learner's greedy reward per step stays below −0.8",
    paper: "a monolithic evaluation function “would have a constantly changing correct action. Such a moving target would make convergence impossible” (§3.1)",
    need: Need { num: 9, den: 10 },
    pass: Check::Flat(|x| flat_fails(&x.summary)),
    measured: |r| {
        let flat: Vec<f64> = r.flat.iter().map(|x| x.summary.greedy_reward_per_step).collect();
        format!("flat greedy reward per step {}", spread_text(&flat, 3))
    },
    paper_only: None,
};

/// Claim 7: "some seeds", so at least one.
pub const ROUTES_ON_9: Claim = Claim {
    number: 7,
    check: "routes: Q15 or Q25 calls Q20 (cell 9) and then one step",
    paper: "“Skills Q15 and Q25 then learned to use Q20 to arrive close to their goal” (§3.2, Fig. 9)",
    need: Need { num: 0, den: 1 },
    pass: Check::Routes(|x| x.built_on_9),
    measured: |r| {
        let on_9 = r.routes.iter().filter(|x| x.built_on_9).count();
        format!("seeds built on Q20: {on_9} of {}", r.routes.len())
    },
    paper_only: None,
};

/// Claim 8, first half.
pub const TRANSFER_FASTER: Claim = Claim {
    number: 8,
    check: "first tenth of eq18 after eq17 earns more per step than eq18 from scratch",
    paper: "“With most of the control strategy already learned from the previous task …” (§3.3)",
    need: Need { num: 8, den: 10 },
    pass: Check::TransferVsScratch(|t, s| t.window_reward > s.window_reward),
    measured: |r| {
        let tw: Vec<f64> = r.transfer.iter().map(|x| x.window_reward).collect();
        let sw: Vec<f64> = r.scratch.iter().map(|x| x.window_reward).collect();
        format!("reward per step in that window: transfer {}, scratch {}", spread_text(&tw, 3), spread_text(&sw, 3))
    },
    paper_only: None,
};

/// Claim 8, second half.
pub const KEEPS_FIND_BLUE: Claim = Claim {
    number: 8,
    check: "Q9 still finds the blue panel optimally after the switch",
    paper: "the hierarchy of Fig. 10(a) is extended, not relearned (Fig. 10(b))",
    need: Need { num: 8, den: 10 },
    pass: Check::Transfer(|x| x.keeps_find_blue),
    measured: |r| {
        let kept = r.transfer.iter().filter(|x| x.keeps_find_blue).count();
        format!("seeds keeping Q9: {kept} of {}", r.transfer.len())
    },
    paper_only: None,
};

/// Every claim of docs/DESIGN.md §4, in the report's order.
pub const CLAIMS: [Claim; 12] = [
    PRIMITIVES_MINUS_ONE,
    SPATIAL_FIRST,
    FUNCTIONAL_TRACES,
    ALL_FOUR_FUNCTIONAL,
    EXACT_TRACES,
    BOTTOM_UP_PEAKS,
    NO_LIGHT_NEVER_ACHIEVED,
    NEAR_OPTIMUM,
    FLAT_FAILS,
    ROUTES_ON_9,
    TRANSFER_FASTER,
    KEEPS_FIND_BLUE,
];

/// One row of the claims table: one check of one claim over the seeds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClaimRow {
    /// The claim's number in docs/DESIGN.md §4.
    pub claim: u8,
    pub check: String,
    pub paper: String,
    /// What was measured besides the pass count.
    pub measured: String,
    pub passed: usize,
    pub total: usize,
    pub needed: usize,
    /// Why the row is printed, not asserted: a claim about the paper's
    /// algorithm ([`Claim::paper_only`]) measured under another setting.
    pub not_asserted: Option<&'static str>,
}

impl ClaimRow {
    pub fn pass(&self) -> bool {
        self.total > 0 && self.passed >= self.needed
    }
}

/// Every claim of [`CLAIMS`] as measured in `r`, trained under `setting`.
/// Claim 7 is listed whatever it measures; nothing here is tuned to pass.
pub fn rows(r: &Results, setting: Setting) -> Vec<ClaimRow> {
    CLAIMS.iter().map(|c| c.row(r, setting)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn need_rounds_up_and_asks_for_at_least_one_seed() {
        assert_eq!(FUNCTIONAL_TRACES.need.of(40), 32);
        assert_eq!(ALL_FOUR_FUNCTIONAL.need.of(10), 5);
        assert_eq!(EXACT_TRACES.need.of(40), 10);
        assert_eq!(BOTTOM_UP_PEAKS.need.of(10), 9);
        assert_eq!(BOTTOM_UP_PEAKS.need.of(20), 18);
        assert_eq!(ROUTES_ON_9.need.of(20), 1);
        assert_eq!(PRIMITIVES_MINUS_ONE.need.of(5), 5);
    }

    /// A curve of one invocation per 100-step bucket with these means.
    fn curve(means: &[f64]) -> Vec<Point> {
        means.iter().enumerate().map(|(i, &m)| Point { start: i as u64 * 100, count: 1, mean: Some(m) }).collect()
    }

    #[test]
    fn mastery_is_the_first_window_three_quarters_of_the_way_to_the_final_level() {
        // 16 buckets at −10, then 16 at −2: the threshold is −10 + 0.75·8 = −4,
        // and a window of 8 starting at bucket i holds 16 − i buckets at −10,
        // so its mean reaches −4 when at most 2 do: from bucket 14.
        let steps: Vec<f64> = (0..32).map(|i| if i < 16 { -10.0 } else { -2.0 }).collect();
        assert_eq!(mastery_step(&curve(&steps)), Some(1_400));
        // Buckets nobody returned in count for nothing.
        let mut gappy = curve(&steps);
        for p in &mut gappy[16..19] {
            *p = Point { count: 0, mean: None, ..*p };
        }
        // From 14: two −10s and three −2s, −5.2; from 15: one −10 and four −2s, −3.6.
        assert_eq!(mastery_step(&gappy), Some(1_500));
    }

    #[test]
    fn no_mastery_step_without_improvement_or_without_enough_curve() {
        assert_eq!(mastery_step(&curve(&[-3.0; 32])), None, "flat: never improved");
        // Q25 under the recommended learner: at its final level at once, then
        // lower as it is called from farther away.
        let falling: Vec<f64> = (0..32).map(|i| if i < 8 { -10.0 } else { -12.8 }).collect();
        assert_eq!(mastery_step(&curve(&falling)), None);
        assert_eq!(mastery_step(&curve(&[-10.0; 15])), None, "shorter than two windows");
        let never = vec![Point { start: 0, count: 0, mean: None }; 32];
        assert_eq!(mastery_step(&never), None, "never invoked");
    }

    #[test]
    fn every_claim_of_design_section_4_is_in_the_table_in_order() {
        let numbers: Vec<u8> = CLAIMS.iter().map(|c| c.number).collect();
        assert_eq!(numbers, [1, 2, 3, 3, 3, 4, 5, 6, 6, 7, 8, 8]);
    }
}
