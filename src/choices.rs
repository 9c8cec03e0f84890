//! Numbering of the choices u (Eq. 3): primitives Q0..Q4, then one skill per
//! feature (Eq. 2) in sensor order — light none/blue/green, floor
//! white/blue/green, then one per cell. In the paper's world: Q5 no light,
//! Q6 blue light, Q7 green light, Q8 white floor, Q9 blue floor, Q10 green
//! floor, Q11..Q25 positions 0..14.

use crate::world::{Action, Floor, Layout, Light};

pub const PRIMITIVES: usize = Action::COUNT;

/// A choice index u: `< PRIMITIVES` is a primitive, otherwise skill `u − PRIMITIVES`.
pub type Choice = usize;

/// The find-panel skills, blue floor and green floor: Q9 and Q10 in every
/// world (the light and floor features come before the cells).
pub const FIND_BLUE: Choice = PRIMITIVES + 4;
pub const FIND_GREEN: Choice = PRIMITIVES + 5;
/// The no-light skill, Q5 in every world.
pub const NO_LIGHT: Choice = PRIMITIVES;
/// The position skills the paper names, in its 5 × 3 world only (cells 0,
/// 4, 9 and 14: Q11, Q15, Q20, Q25).
pub const POSITION_0: Choice = 11;
pub const POSITION_4: Choice = 15;
pub const POSITION_9: Choice = 20;
pub const POSITION_14: Choice = 25;

pub fn choice_count(layout: Layout) -> usize {
    PRIMITIVES + layout.features()
}

pub fn is_primitive(u: Choice) -> bool {
    u < PRIMITIVES
}

/// The choice that pursues feature `f`.
pub fn skill_choice(f: usize) -> Choice {
    PRIMITIVES + f
}

/// What the feature of skill choice `u` is, in words: "blue floor", "position 4".
pub fn feature_label(u: Choice) -> String {
    let f = u - PRIMITIVES;
    match f {
        0..3 => format!("{} light", Light::ALL[f].name()),
        3..6 => format!("{} floor", Floor::ALL[f - 3].name()),
        _ => format!("position {}", f - 6),
    }
}

/// The paper's comment for a choice: "Down", "Find blue panel", "Spatial location 0".
pub fn description(u: Choice) -> String {
    if is_primitive(u) {
        return Action::from_index(u).name().to_string();
    }
    let f = u - PRIMITIVES;
    match f {
        0 => "Find no signal light".into(),
        1 => "Find blue signal light".into(),
        2 => "Find green signal light".into(),
        3 => "Find white floor".into(),
        4 => "Find blue panel".into(),
        5 => "Find green panel".into(),
        _ => format!("Spatial location {}", f - 6),
    }
}

/// Short name: "Q9".
pub fn name(u: Choice) -> String {
    format!("Q{u}")
}

/// The group of choice `u`, as the page's pickers list them: "primitive",
/// "light", "floor" or "position" (the sensor whose feature the skill pursues).
pub fn group(u: Choice) -> &'static str {
    if is_primitive(u) {
        return "primitive";
    }
    match u - PRIMITIVES {
        0..3 => "light",
        3..6 => "floor",
        _ => "position",
    }
}

/// The sensor value skill `u` pursues, for light and floor skills: "none",
/// "blue", "green" (lights) or "white", "blue", "green" (floors).
pub fn colour(u: Choice) -> Option<&'static str> {
    match u.checked_sub(PRIMITIVES)? {
        f @ 0..3 => Some(Light::ALL[f].name()),
        f @ 3..6 => Some(Floor::ALL[f - 3].name()),
        _ => None,
    }
}

/// The cell position skill `u` pursues.
pub fn cell(u: Choice) -> Option<u32> {
    let f = u.checked_sub(PRIMITIVES)?;
    (f >= 6).then(|| (f - 6) as u32)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_follow_the_numbering() {
        let groups: Vec<_> = (0..13).map(group).collect();
        assert_eq!(&groups[..5], ["primitive"; 5]);
        assert_eq!(&groups[5..8], ["light"; 3]);
        assert_eq!(&groups[8..11], ["floor"; 3]);
        assert_eq!(&groups[11..], ["position"; 2]);
        assert_eq!(
            (colour(4), colour(6), colour(8), colour(10), colour(11)),
            (None, Some("blue"), Some("white"), Some("green"), None)
        );
        assert_eq!((cell(10), cell(11), cell(25)), (None, Some(0), Some(14)));
        assert_eq!(feature_label(25), "position 14");
    }
}
