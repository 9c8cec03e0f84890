//! What the world and the learner's parameters fix for a whole run: the
//! choice count, γ^k, which features hold where, the weight of B in each
//! choice, the options resolved ([`Policy`]) and the choices open to a
//! chooser (docs/DESIGN.md §3 rule 4).

use serde::{Deserialize, Serialize};

use super::policy::Policy;
use super::rows::Rows;
use crate::choices::{Choice, PRIMITIVES, cell, choice_count, is_primitive};
use crate::config::{BottomUpIn, LearnerConfig};
use crate::mask::Mask;
use crate::world::{Layout, StateId};

/// What the world and the parameters fix for the whole run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(from = "Stored")]
pub struct Model {
    pub layout: Layout,
    pub choices: usize,
    pub params: LearnerConfig,
    /// γ^k for k = 0..=max_skill_steps, by repeated multiplication (portable).
    pub(super) gamma_pow: Vec<f64>,
    /// Per state: the skill choices whose feature holds there.
    pub(super) holding: Vec<Mask>,
    pub(super) skills_mask: Mask,
    /// Per choice: the weight of B^u in a skill's choice (w_B or 0).
    pub(super) bottom_up_weight: Vec<f64>,
    /// The options resolved for the step (derived: never in a snapshot).
    #[serde(skip)]
    pub(super) policy: Policy,
    /// Which states have rows in the tables (never in a snapshot: every
    /// state on load, or the tables' own list, [`super::Tables::states`]).
    #[serde(skip)]
    pub rows: Rows,
}

/// A model as a snapshot holds it: every field but the policy, which is
/// resolved again on load.
#[derive(Deserialize)]
struct Stored {
    layout: Layout,
    choices: usize,
    params: LearnerConfig,
    gamma_pow: Vec<f64>,
    holding: Vec<Mask>,
    skills_mask: Mask,
    bottom_up_weight: Vec<f64>,
}

impl From<Stored> for Model {
    fn from(s: Stored) -> Model {
        let Stored { layout, choices, params, gamma_pow, holding, skills_mask, bottom_up_weight } = s;
        let mut m = Model {
            layout,
            choices,
            params,
            gamma_pow,
            holding,
            skills_mask,
            bottom_up_weight,
            policy: Policy::default(),
            rows: Rows::every(layout),
        };
        m.policy = Policy::new(&m.params, m.choices, m.skills_mask, m.spatial_mask());
        m
    }
}

impl Model {
    /// The model with a row for every state ([`Model::with_rows`] for others).
    pub fn new(layout: Layout, params: &LearnerConfig) -> Model {
        Model::with_rows(layout, params, Rows::every(layout))
    }

    pub fn with_rows(layout: Layout, params: &LearnerConfig, rows: Rows) -> Model {
        let choices = choice_count(layout);
        let holding = (0..layout.states() as StateId)
            .map(|x| layout.features_of(x).iter().map(|&f| PRIMITIVES + f).collect())
            .collect();
        let mut m = Model {
            layout,
            choices,
            params: params.clone(),
            gamma_pow: Vec::new(),
            holding,
            skills_mask: Mask::low(choices) & !Mask::low(PRIMITIVES),
            bottom_up_weight: Vec::new(),
            policy: Policy::default(),
            rows,
        };
        m.set_params(params);
        m
    }

    pub fn set_params(&mut self, params: &LearnerConfig) {
        self.params = params.clone();
        let mut g = Vec::with_capacity(params.max_skill_steps as usize + 1);
        let mut p = 1.0;
        for _ in 0..=params.max_skill_steps {
            g.push(p);
            p *= params.gamma.number();
        }
        self.gamma_pow = g;
        self.bottom_up_weight = (0..self.choices)
            .map(|u| match params.bottom_up_in {
                BottomUpIn::Skills if is_primitive(u) => 0.0,
                _ => params.bottom_up_weight,
            })
            .collect();
        self.policy = Policy::new(params, self.choices, self.skills_mask, self.spatial_mask());
    }

    /// The position skills, one per cell (not a field: the model is part
    /// of every checksum and snapshot).
    #[inline]
    pub fn spatial_mask(&self) -> Mask {
        let first = (PRIMITIVES..self.choices).find(|&u| cell(u).is_some()).unwrap_or(self.choices);
        self.skills_mask & !Mask::low(first)
    }

    pub fn skills(&self) -> usize {
        self.choices - PRIMITIVES
    }

    /// Whether skill choice `u`'s feature holds in `x`.
    #[inline]
    pub fn holds(&self, u: Choice, x: StateId) -> bool {
        self.holding[x as usize].has(u)
    }

    /// The choices open to a chooser with `depth` skills on the stack
    /// (docs/DESIGN.md §3 rule 4): primitives always; skills below the depth cap whose
    /// feature does not already hold, and (by default) not already on the stack.
    #[inline]
    pub fn available(&self, x: StateId, depth: usize, stack_mask: Mask) -> Mask {
        self.available_locked(x, depth, stack_mask, Mask::EMPTY)
    }

    /// [`Model::available`] with stratification: the skills in `locked` (not
    /// mastered yet) are open to the top level only (depth 0).
    #[inline]
    pub fn available_locked(&self, x: StateId, depth: usize, stack_mask: Mask, locked: Mask) -> Mask {
        let mut skills = Mask::EMPTY;
        if depth < self.params.max_depth as usize {
            skills = self.skills_mask & !self.holding[x as usize];
            if self.params.mask_stack {
                skills &= !stack_mask;
            }
            if depth > 0 {
                skills &= !locked;
            }
        }
        Mask::low(PRIMITIVES) | skills
    }

    /// The choices open to skill `skill` alone on the stack: the mask Eq. 11
    /// uses for a skill that is not on the stack (shared experience), as in
    /// [`super::Nested::greedy_choice`].
    #[inline]
    pub fn alone(&self, x: StateId, skill: Choice, locked: Mask) -> Mask {
        self.available_locked(x, 1, Mask::bit(skill), locked) & self.policy.open_to(skill)
    }

    /// The row of state `x` in the tables ([`Rows`]).
    #[inline(always)]
    pub fn row(&self, x: StateId) -> usize {
        self.rows.row(x)
    }

    /// How far Q^(f+1)(x, u) lies from Q^f(x, u) in the Q table.
    #[inline(always)]
    pub fn skill_stride(&self) -> usize {
        self.rows.len() * self.choices
    }

    /// Where Q^skill(x, ·) starts in the Q table: `q[(f · rows + row(x)) · choices + u]`.
    #[inline(always)]
    pub fn q_index(&self, skill: Choice, x: StateId) -> usize {
        ((skill - PRIMITIVES) * self.rows.len() + self.rows.row(x)) * self.choices
    }
}
