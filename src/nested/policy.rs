//! The learner's options beyond the paper's parameters, resolved once when
//! the model is built ([`super::Model::set_params`]): where r_EXT is counted,
//! the discount, what crystallisation settles, and what shared experience
//! shares with whom (docs/DESIGN.md §5, §8). The step asks these values
//! instead of branching on the configuration. Derived from the parameters
//! and the layout, so never in a snapshot: rebuilt when a model is loaded.

use crate::choices::PRIMITIVES;
use crate::choices::{Choice, is_primitive};
use crate::config::{AcrossCompletion, Discount, ExternalReward, LearnerConfig, PositionChoices, Share};
use crate::mask::Mask;

use super::crystal::Crystal;

/// The options the step asks.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Policy {
    /// r_EXT enters a skill choice's r_TOTAL too (`external_reward:
    /// every_level`), not only a primitive's (Eq. 10).
    every_level: bool,
    /// How a call of K steps is discounted (Eq. 11).
    pub(super) discount: Discount,
    /// c in the factor c + (1 − c)·s_f a crystallising skill puts on its η_Q
    /// (Eq. 12; `eta_q_crystallised`) and on its w_u·B^u (Eq. 8;
    /// `bottom_up_weight_crystallised`): exactly 1 when c = 1.
    eta_settles: f64,
    b_settles: f64,
    pub(super) share: Sharing,
    /// Per chooser (0 the top level, 1 + f skill f): the choices it may
    /// ever choose among (`position_choices`; every choice but for a
    /// position skill under `"moves"`), ANDed with what is open in a state.
    open: Vec<Mask>,
    /// Per choice c: the skills that may choose it, so a run of c is
    /// shared only with those (docs/DESIGN.md §8).
    chosen_by: Vec<Mask>,
}

/// Shared experience (`share`, `share_across_completion`, docs/DESIGN.md §8).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Sharing {
    /// Whether it is on at all: the runs then track the skills pushed
    /// above them and whose feature held on their way.
    pub(super) on: bool,
    /// The skills a primitive step is shared with (empty: none).
    pub(super) steps: Mask,
    /// Whether a skill's run that ended by its own rule is shared.
    pub(super) runs: bool,
    /// Whether the runs note a completion on their way (it limits sharing).
    pub(super) notes_completions: bool,
    pub(super) across: AcrossCompletion,
}

impl Policy {
    /// The options of `params` for a model of `choices` choices whose skills
    /// are `skills` and position skills `spatial`.
    pub fn new(params: &LearnerConfig, choices: usize, skills: Mask, spatial: Mask) -> Policy {
        let share = params.share;
        let moves_only = match params.position_choices {
            PositionChoices::All => Mask::EMPTY,
            PositionChoices::Moves => spatial,
        };
        let open = |u: Choice| if moves_only.has(u) { Mask::low(PRIMITIVES) } else { Mask::FULL };
        Policy {
            open: std::iter::once(Mask::FULL).chain((PRIMITIVES..choices).map(open)).collect(),
            chosen_by: (0..choices).map(|c| if is_primitive(c) { skills } else { skills & !moves_only }).collect(),
            every_level: params.external_reward == ExternalReward::EveryLevel,
            discount: params.discount,
            eta_settles: params.eta_q_crystallised,
            b_settles: params.bottom_up_weight_crystallised,
            share: Sharing {
                on: share != Share::Off,
                steps: match share {
                    Share::Primitives | Share::All => skills,
                    Share::Spatial => spatial,
                    Share::Off | Share::Returns => Mask::EMPTY,
                },
                runs: matches!(share, Share::Returns | Share::Spatial | Share::All),
                notes_completions: share != Share::Off && params.share_across_completion != AcrossCompletion::Always,
                across: params.share_across_completion,
            },
        }
    }

    /// The choices chooser `chooser` (0 the top level, 1 + f skill f) may
    /// choose among.
    #[inline(always)]
    pub fn open(&self, chooser: usize) -> Mask {
        self.open[chooser]
    }

    /// The choices skill `skill` may choose among ([`Policy::open`] of its chooser number).
    #[inline(always)]
    pub fn open_to(&self, skill: Choice) -> Mask {
        self.open[1 + skill - PRIMITIVES]
    }

    /// The skills that may choose `c`.
    #[inline(always)]
    pub fn chosen_by(&self, c: Choice) -> Mask {
        self.chosen_by[c]
    }

    /// Eq. 10's r_EXT in the r_TOTAL of returned choice `u`, the arrival
    /// step's reward `reward`: counted once, where the primitive was issued
    /// (docs/DESIGN.md §3 rule 7; with `every_level`, at every level).
    #[inline]
    pub fn r_ext(&self, u: Choice, reward: f64) -> f64 {
        if is_primitive(u) || self.every_level { reward } else { 0.0 }
    }

    /// Skill number `skill`'s η_Q (Eq. 12): η_Q·(c + (1 − c)·s_f) while it
    /// crystallises ([`Crystal::settled`]), η_Q when crystallisation is off.
    #[inline]
    pub fn eta(&self, eta_q: f64, crystal: Option<&Crystal>, skill: usize) -> f64 {
        crystal.map_or(eta_q, |cr| eta_q * cr.settled(skill, self.eta_settles))
    }

    /// Skill number `skill`'s factor on w_u·B^u (Eq. 8): c + (1 − c)·s_f
    /// while it crystallises, 1 when crystallisation is off.
    #[inline]
    pub fn b_factor(&self, crystal: Option<&Crystal>, skill: usize) -> f64 {
        crystal.map_or(1.0, |cr| cr.settled(skill, self.b_settles))
    }
}
