//! The executing part of the learner: the call stack of active skill
//! invocations (docs/DESIGN.md §3 rule 1) and the tie-breaking RNG.

use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;
use serde::{Deserialize, Serialize};

use super::Model;
use crate::choices::{Choice, PRIMITIVES};
use crate::config::Share;
use crate::mask::Mask;
use crate::world::StateId;

/// One active skill invocation on the call stack.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct Frame {
    /// The skill's choice index (≥ PRIMITIVES).
    pub skill: Choice,
    /// x_invoked (Eq. 14): where its chooser invoked it.
    pub invoked: StateId,
    /// Primitive steps this invocation has run (its K so far).
    pub steps: u32,
    /// Σ r_TOTAL of its decisions: the performance it will return (Eq. 9).
    pub(super) sum: f64,
    /// The same, discounted from the invocation's start (SMDP return).
    pub(super) disc: f64,
    /// The decision it is waiting on: made in `dec_state`, choosing
    /// `dec_choice`, after `dec_start` of its steps.
    pub(super) dec_state: StateId,
    pub(super) dec_choice: Choice,
    pub(super) dec_start: u32,
    /// Shared experience only (zero, and left out of snapshots, when off):
    /// the skills whose feature held at an arrival of this run that did not
    /// end it, and the skills pushed above it during the run.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub(super) held: Mask,
    #[serde(default, skip_serializing_if = "is_zero")]
    pub(super) above: Mask,
    /// Shared experience that stops at a completion only
    /// (`share_across_completion` `false` or `"terminal"`; false, and left
    /// out of snapshots, otherwise): the task was completed at an arrival of
    /// this run.
    #[serde(default, skip_serializing_if = "is_false")]
    pub(super) crossed: bool,
}

fn is_zero(m: &Mask) -> bool {
    m.is_empty()
}

fn is_false(b: &bool) -> bool {
    !*b
}

/// The executing part of a learner: the call stack and the tie-breaking RNG.
/// Greedy rollouts run on a copy of it against frozen tables.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Runtime {
    pub stack: Vec<Frame>,
    /// Bit u set when skill choice u is on the stack.
    pub(super) stack_mask: Mask,
    #[serde(with = "crate::rng_text")]
    pub(super) rng: Pcg64Mcg,
    /// Makes the next top-level choice this one (traces).
    pub forced_top: Option<Choice>,
    /// The primitive executed by the last step.
    pub last_primitive: Option<Choice>,
    /// Scratch for a step's choice scores, one per choice (never stored:
    /// a stack array as long as the largest world's choices costs a 2 KB
    /// clear every step).
    #[serde(skip)]
    pub(super) scores: Vec<f64>,
}

impl Runtime {
    pub fn new(seed: u64) -> Runtime {
        Runtime {
            stack: Vec::new(),
            stack_mask: Mask::EMPTY,
            rng: Pcg64Mcg::seed_from_u64(seed),
            forced_top: None,
            last_primitive: None,
            scores: Vec::new(),
        }
    }

    /// Pushes an invocation of skill `u` chosen in `x` (docs/DESIGN.md §3
    /// rule 3). With `note_above` (shared experience), each run below notes
    /// it was pushed above them.
    #[inline]
    pub(super) fn push(&mut self, u: Choice, x: StateId, note_above: bool) {
        if note_above {
            for f in &mut self.stack {
                f.above.insert(u);
            }
        }
        self.stack.push(Frame {
            skill: u,
            invoked: x,
            steps: 0,
            sum: 0.0,
            disc: 0.0,
            dec_state: x,
            dec_choice: u,
            dec_start: 0,
            held: Mask::EMPTY,
            above: Mask::EMPTY,
            crossed: false,
        });
        self.stack_mask.insert(u);
    }

    /// Pops the innermost invocation, which the cut reached (docs/DESIGN.md
    /// §3 rule 5). With `mask_stack` a skill is on the stack at most once.
    #[inline]
    pub(super) fn pop(&mut self, mask_stack: bool) -> Frame {
        let f = self.stack.pop().expect("a frame to pop");
        if mask_stack {
            self.stack_mask.remove(f.skill);
        } else {
            self.stack_mask = self.stack.iter().map(|g| g.skill).collect();
        }
        f
    }

    /// Drops every invocation in progress, uncredited (caps changed live).
    pub fn abandon_stack(&mut self) {
        self.stack.clear();
        self.stack_mask = Mask::EMPTY;
    }

    /// Checks a stack loaded from a snapshot: every index in range, every
    /// invocation under its step cap, the mask matching the frames, each frame
    /// waiting on the one above it.
    pub(super) fn check(&self, m: &Model) -> Result<(), crate::ConfigError> {
        use crate::error::{ConfigError, check_finite, check_int};
        let (nc, ns) = (m.choices, m.layout.states() as StateId);
        let p = &m.params;
        check_int("learner.runtime.stack", self.stack.len(), 0, p.max_depth as usize)?;
        let mut mask = Mask::EMPTY;
        for (i, f) in self.stack.iter().enumerate() {
            let at = format!("learner.runtime.stack[{i}]");
            check_int(&format!("{at}.skill"), f.skill, PRIMITIVES, nc - 1)?;
            check_int(&format!("{at}.invoked"), f.invoked, 0, ns - 1)?;
            check_int(&format!("{at}.dec_state"), f.dec_state, 0, ns - 1)?;
            check_int(&format!("{at}.dec_choice"), f.dec_choice, 0, nc - 1)?;
            check_int(&format!("{at}.steps"), f.steps, 0, p.max_skill_steps - 1)?;
            check_int(&format!("{at}.dec_start"), f.dec_start, 0, f.steps)?;
            check_finite(&format!("{at}.sum"), &[f.sum, f.disc])?;
            if p.share == Share::Off && !(f.held | f.above).is_empty() {
                return Err(ConfigError::new(format!("{at}.held"), "must be absent when learner.share is off"));
            }
            if !((f.held | f.above) & !m.skills_mask).is_empty() {
                return Err(ConfigError::new(format!("{at}.held"), "names a choice that is not a skill"));
            }
            let pushed: Mask = self.stack[i + 1..].iter().map(|g| g.skill).collect();
            if p.share != Share::Off && f.above & pushed != pushed {
                return Err(ConfigError::new(format!("{at}.above"), "must include every skill above it"));
            }
            if p.mask_stack && mask.has(f.skill) {
                return Err(ConfigError::new(format!("{at}.skill"), "is already on the stack"));
            }
            if let Some(next) = self.stack.get(i + 1)
                && f.dec_choice != next.skill
            {
                return Err(ConfigError::new(format!("{at}.dec_choice"), "must be the skill invoked above it"));
            }
            mask.insert(f.skill);
        }
        if mask != self.stack_mask {
            return Err(ConfigError::new("learner.runtime.stack_mask", "does not match the stack"));
        }
        if self.forced_top.is_some() {
            return Err(ConfigError::new("learner.runtime.forced_top", "must be null"));
        }
        if let Some(u) = self.last_primitive {
            check_int("learner.runtime.last_primitive", u, 0, PRIMITIVES - 1)?;
        }
        Ok(())
    }

    /// An empty stack with the same RNG state.
    pub fn fresh_copy(&self) -> Runtime {
        Runtime {
            stack: Vec::new(),
            stack_mask: Mask::EMPTY,
            rng: self.rng.clone(),
            forced_top: None,
            last_primitive: None,
            scores: Vec::new(),
        }
    }
}
