//! `nestedq`: headless runs of the Nested Q-learning engine, and the paper's
//! experiments at scale (`reproduce`, `sweep`, `merge`).

mod beyond;
mod figures;
mod progress;
mod report;
mod reproduce;
mod sweep;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::builder::{PossibleValuesParser, TypedValueParser};
use clap::{Parser, Subcommand, ValueEnum};
use nestedq::config::{Config, LearnerKind, Setting};
use nestedq::inspect;
use nestedq::intervals;
use nestedq::presets::{self, PRESETS};
use nestedq::summary::{self, RunSummary};
use nestedq::world::Light;
use nestedq::{ConfigError, Simulation, choices, link};

#[derive(Parser)]
#[command(name = "nestedq", version = nestedq::version::TAG, about = "Nested Q-learning (Digney 1996) in the paper's gridworld")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// What to run: a preset, optionally replaced by a configuration file, with overrides.
#[derive(clap::Args)]
struct Experiment {
    /// Preset: the paper's eq16, eq17, eq18, routes, transfer; rooms and four-rooms beyond it.
    #[arg(long, default_value = "eq16", value_parser = clap::builder::PossibleValuesParser::new(PRESETS))]
    preset: String,
    /// A configuration JSON file (see `nestedq config`); replaces the preset.
    #[arg(long, conflicts_with = "link")]
    config: Option<std::path::PathBuf>,
    /// A playground share link (`http://…/#v1.…`), its hash or the bare
    /// `v1.…` payload: runs the experiment it describes; replaces the preset.
    #[arg(long)]
    link: Option<String>,
    /// Total training steps, shared among the phases in proportion to their
    /// lengths [default: the preset's, e.g. 1,000,000 for eq16].
    #[arg(long)]
    steps: Option<u64>,
    /// Seed of the run's PRNG [default: the configuration's, 1 for presets].
    #[arg(long)]
    seed: Option<u64>,
    /// Which learner.
    #[arg(long, value_enum)]
    learner: Option<LearnerArg>,
    /// The learner fields beyond the paper: paper-literal (Q from 0,
    /// exploration never fades, no sharing; the paper's experiments) or
    /// recommended (diameter start values but the position skills' moves
    /// from 0, crystallisation that also settles η_Q and w_B·B, shared
    /// experience that reaches past a completion only the skills it ends:
    /// version 2's defaults) [default: the configuration's].
    #[arg(long, value_parser = setting_parser())]
    setting: Option<Setting>,
}

/// `--setting`'s values: every named setting, by [`Setting::name`], so a new
/// setting is on the command line as soon as it is in [`Setting::ALL`].
fn setting_parser() -> impl TypedValueParser<Value = Setting> {
    PossibleValuesParser::new(Setting::ALL.map(Setting::name))
        .map(|name| Setting::from_name(&name).expect("one of the possible values"))
}

#[derive(Clone, Copy, ValueEnum)]
enum LearnerArg {
    Nested,
    Flat,
}

#[derive(Subcommand)]
enum Command {
    /// Train and report reward, bottom-up responses and traces.
    Run {
        #[command(flatten)]
        experiment: Experiment,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Train, then print a skill's greedy trace as in the paper's Tables 1–4.
    Trace {
        #[command(flatten)]
        experiment: Experiment,
        /// The top-level choice to trace (9 = find blue panel, 10 = find green panel).
        #[arg(long, default_value_t = 9)]
        skill: usize,
        /// The panel configuration, by name.
        #[arg(long, default_value = "World1")]
        world: String,
        /// Start cell [default: the world's start].
        #[arg(long)]
        start: Option<u32>,
        /// Signal light [default: the skill's colour for Q9/Q10, else the first light].
        #[arg(long, value_enum)]
        light: Option<LightArg>,
    },
    /// Print a preset's configuration as JSON, to edit and pass to --config.
    Config {
        #[arg(long, default_value = "eq16", value_parser = clap::builder::PossibleValuesParser::new(PRESETS))]
        preset: String,
        /// Print the share link (`v1.…`) of the configuration instead.
        #[arg(long)]
        link: bool,
    },
    /// Print the share link of an experiment: the playground's address (--base,
    /// or the published page once it is set) followed by `#v1.…`; `run --link`
    /// replays it.
    Link {
        #[command(flatten)]
        experiment: Experiment,
        /// The playground's address to link to, e.g. https://user.github.io/repo/
        /// [default: the published page, when one is set in src/link.rs].
        #[arg(long)]
        base: Option<String>,
    },
    /// Run every experiment of the paper over many seeds, in parallel, and
    /// write a report: claims table, trace tables, figures (SVG).
    Reproduce {
        /// N seeds for every experiment: first-seed, first-seed + 1, …
        #[arg(long, default_value_t = 20, value_parser = clap::value_parser!(u64).range(1..=10_000))]
        seeds: u64,
        /// The first seed (the last, first-seed + seeds − 1, at most 2^53 − 1).
        #[arg(long, default_value_t = 1)]
        first_seed: u64,
        /// Directory for index.md, claims.json and the figures (created if missing).
        #[arg(long, default_value = "report")]
        out: PathBuf,
        /// Scale every experiment's step counts (1 = the presets' defaults,
        /// 0.02 = a quick smoke run); recorded in the report. In (0, 10].
        #[arg(long, default_value_t = 1.0, value_parser = parse_scale)]
        steps_scale: f64,
        /// The learner setting every experiment runs with (recorded in the report).
        #[arg(long, value_parser = setting_parser(), default_value = "paper-literal")]
        setting: Setting,
        /// Instead of the paper's report: steps and training time to a
        /// near-optimal greedy policy under each setting (paper-literal and
        /// recommended) in the paper's world, 6×4, 8×5, 8×8
        /// and rooms (30 M-step budget at scale 1), and claim 7 under each;
        /// writes beyond.md and beyond.json.
        #[arg(long, conflicts_with = "setting")]
        beyond: bool,
    },
    /// Run the cross product of settings × seeds, one JSON line per run (the
    /// `run --json` object plus `index`, `of` and `settings`).
    Sweep {
        #[command(flatten)]
        experiment: Experiment,
        /// PATH=V1,V2,…: a setting and its values; repeat for more axes. A
        /// learner field may be named alone (eta_q = learner.eta_q); values
        /// are JSON (commas inside a JSON value are its own), or bare words as
        /// strings (world.after_completion=stay,start).
        #[arg(long = "set", value_name = "PATH=V1,V2,…")]
        sets: Vec<String>,
        /// N seeds for every combination: first-seed, first-seed + 1, …
        #[arg(long, default_value_t = 10, value_parser = clap::value_parser!(u64).range(1..=100_000))]
        seeds: u64,
        /// The first seed (the last, first-seed + seeds − 1, at most 2^53 − 1);
        /// the page's Seeds panel runs seeds from its experiment's seed.
        #[arg(long, default_value_t = 1)]
        first_seed: u64,
        /// I/N: run only every N-th run, starting at run I (0 ≤ I < N), e.g.
        /// one task of a Slurm array job; `merge` puts the shards together.
        #[arg(long, value_name = "I/N")]
        shard: Option<String>,
        /// Output file [default: standard output].
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Combine sweep shards (JSON lines) and print a summary table per setting.
    Merge {
        /// The shards' files.
        #[arg(required = true)]
        files: Vec<PathBuf>,
        /// Also write the merged lines, sorted by run index, to this file.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Bootstrap resamples behind each 95% interval (IQM, median).
        #[arg(long, value_name = "N", default_value_t = intervals::DEFAULT_RESAMPLES,
              value_parser = clap::value_parser!(u32).range(1..=intervals::MAX_RESAMPLES as i64))]
        resamples: u32,
        /// The seed of the bootstrap's resampling (the same seed, the same intervals).
        #[arg(long, value_name = "SEED", default_value_t = 0)]
        bootstrap_seed: u64,
    },
}

fn parse_scale(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v > 0.0 && v <= 10.0 => Ok(v),
        _ => Err(format!("must be a number in (0, 10], got {s}")),
    }
}

#[derive(Clone, Copy, ValueEnum)]
enum LightArg {
    None,
    Blue,
    Green,
}

impl Experiment {
    fn config(&self) -> Result<Config, String> {
        let mut config = match (&self.config, &self.link) {
            (Some(path), _) => {
                let text = read_text(path, nestedq::config::MAX_CONFIG_BYTES)?;
                Config::from_json(&text).map_err(|e| format!("{}: {e}", path.display()))?
            }
            (None, Some(l)) => {
                let config = link::decode(l).map_err(|e| format!("--link: {e}"))?;
                if let Some(other) =
                    link::engine(l).map_err(|e| format!("--link: {e}"))?.filter(|t| t != nestedq::version::TAG)
                {
                    eprintln!(
                        "note: --link was made by engine {other}, this is {}: the run may differ from the one it was shared from",
                        nestedq::version::TAG
                    );
                }
                config
            }
            (None, None) => presets::preset(&self.preset).map_err(|e| e.to_string())?,
        };
        if let Some(seed) = self.seed {
            config.seed = seed;
        }
        if let Some(l) = self.learner {
            config.learner.kind = match l {
                LearnerArg::Nested => LearnerKind::Nested,
                LearnerArg::Flat => LearnerKind::Flat,
            };
        }
        if let Some(steps) = self.steps {
            share_steps(&mut config, steps);
        }
        if let Some(s) = self.setting {
            config = config.under(s);
        }
        config.validate().map_err(|e| e.to_string())?;
        Ok(config)
    }
}

/// Shares `steps` among the phases in proportion to their lengths; the last
/// phase takes the remainder.
fn share_steps(config: &mut Config, steps: u64) {
    let old = config.total_steps().max(1) as u128;
    let n = config.phases.len();
    let mut given = 0;
    for (i, p) in config.phases.iter_mut().enumerate() {
        p.steps = if i + 1 == n { steps - given } else { (p.steps as u128 * steps as u128 / old) as u64 };
        given += p.steps;
    }
}

/// A file's text, refusing anything larger than `limit` bytes (so `/dev/zero`
/// or a huge file is an error, not an out-of-memory) or not UTF-8.
pub(crate) fn read_text(path: &std::path::Path, limit: usize) -> Result<String, String> {
    use std::io::Read;
    let file = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut bytes = Vec::new();
    file.take(limit as u64 + 1).read_to_end(&mut bytes).map_err(|e| format!("{}: {e}", path.display()))?;
    if bytes.len() > limit {
        return Err(format!("{}: larger than {limit} bytes, the most accepted", path.display()));
    }
    String::from_utf8(bytes).map_err(|_| format!("{}: not UTF-8 text", path.display()))
}

/// `println!` panics when stdout is gone (a closed pipe: `nestedq sweep … |
/// head`) or cannot be written (a full disk). Neither is a bug: a closed pipe
/// ends the program quietly, as it does other Unix tools, and a failed write
/// with one line naming it; every other panic keeps the default report.
fn quiet_stdout_errors() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let message = info.payload().downcast_ref::<String>().map_or("", String::as_str);
        if let Some(why) = message.strip_prefix("failed printing to stdout: ") {
            if why.starts_with("Broken pipe") {
                std::process::exit(0);
            }
            eprintln!("error: writing to stdout: {why}");
            std::process::exit(1);
        }
        default(info);
    }));
}

fn main() -> ExitCode {
    quiet_stdout_errors();
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}

fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
        Command::Run { experiment, json } => {
            let config = experiment.config()?;
            let (_, s) = run_with_bar(&config)?;
            if json {
                println!("{}", serde_json::to_string(&s).expect("summaries serialise"));
            } else {
                print_summary(&s);
            }
            Ok(())
        }
        Command::Trace { experiment, skill, world, start, light } => {
            let config = experiment.config()?;
            let (sim, _) = run_with_bar(&config)?;
            print!("{}", trace_text(&sim, skill, &world, start, light).map_err(|e| e.to_string())?);
            Ok(())
        }
        Command::Config { preset, link } => {
            let c = presets::preset(&preset).map_err(|e| e.to_string())?;
            println!("{}", if link { link::encode(&c) } else { c.to_json() });
            Ok(())
        }
        Command::Link { experiment, base } => {
            let config = experiment.config()?;
            match base.as_deref().or((!link::PUBLISHED_PAGE.is_empty()).then_some(link::PUBLISHED_PAGE)) {
                Some(base) => println!("{}", link::with_base(base, &config).map_err(|e| e.to_string())?),
                None => {
                    println!("{}", link::encode(&config));
                    eprintln!(
                        "note: no published page is set, so this is the bare payload (`run --link` takes it); \
                         pass --base URL, the playground's address, for a link a browser opens"
                    );
                }
            }
            Ok(())
        }
        Command::Reproduce { seeds, first_seed, out, steps_scale, setting, beyond } => {
            sweep_seeds(first_seed, seeds)?;
            let args: Vec<String> = std::env::args().skip(1).collect();
            let command = format!("nestedq {}", args.join(" "));
            if beyond {
                return beyond::run(beyond::Args { seeds, first_seed, out, steps_scale, command });
            }
            reproduce::run(reproduce::Args { seeds, first_seed, out, steps_scale, setting, command })
        }
        Command::Sweep { experiment, sets, seeds, first_seed, shard, out } => {
            let base = experiment.config()?;
            sweep::run(sweep::Args { base, sets, seeds, first_seed, shard, out })
        }
        Command::Merge { files, out, resamples, bootstrap_seed } => {
            sweep::merge(&files, out.as_ref(), intervals::Bootstrap { resamples, seed: bootstrap_seed })
        }
    }
}

/// Refuses `--first-seed` when the last seed would pass 2^53 − 1.
fn sweep_seeds(first: u64, count: u64) -> Result<(), String> {
    nestedq::sweep::seed_range(first, count, u64::MAX, ("--first-seed", "--seeds"))
        .map(|_| ())
        .map_err(|e| e.to_string())
}

/// [`summary::run`] with a progress bar of its steps on a terminal.
fn run_with_bar(config: &Config) -> Result<(Simulation, RunSummary), String> {
    let bar = progress::steps("run", config.total_steps());
    let result = summary::run_reporting(config, |n| bar.inc(n)).map_err(|e| e.to_string());
    bar.finish_and_clear();
    result
}

fn trace_text(
    sim: &Simulation,
    skill: usize,
    world_name: &str,
    start: Option<u32>,
    light: Option<LightArg>,
) -> Result<String, ConfigError> {
    let nested = sim.nested().ok_or_else(|| ConfigError::new("learner", "traces need the nested learner"))?;
    let world = sim.world();
    let wc = world.config();
    let last = nested.model().choices - 1;
    if skill > last {
        return Err(ConfigError::new("--skill", format!("must be a choice in [0, {last}], got {skill}")));
    }
    if let Some(s) = start.filter(|&s| s as usize >= wc.cells()) {
        return Err(ConfigError::new("--start", format!("must be a cell in [0, {}], got {s}", wc.cells() - 1)));
    }
    let configuration = wc.configuration_index(world_name).ok_or_else(|| {
        let names: Vec<_> = wc.configurations.iter().map(|c| c.name.as_str()).collect();
        ConfigError::new("--world", format!("no configuration \"{world_name}\"; one of {}", names.join(", ")))
    })?;
    let light_index = match light {
        None => inspect::default_light_index(world, skill),
        Some(l) => {
            let l = match l {
                LightArg::None => Light::None,
                LightArg::Blue => Light::Blue,
                LightArg::Green => Light::Green,
            };
            wc.light_index(l)
                .ok_or_else(|| ConfigError::new("--light", format!("the light sequence never shows {}", l.name())))?
        }
    };
    let t = inspect::trace(nested, world, sim.rules(), skill, configuration, start.unwrap_or(wc.start), light_index)?;
    Ok(format!(
        "Skill Q{skill}: {} ({}, start {}, {} light)\n{}{} primitive steps, {}\n",
        choices::description(skill),
        t.world,
        t.start,
        t.light.name(),
        t.table(),
        t.steps,
        if t.reached { "reached its feature" } else { "aborted by the step cap" }
    ))
}

fn print_summary(s: &RunSummary) {
    println!(
        "{} learner, preset {}, seed {}, {} steps, {} task completions",
        match s.learner {
            LearnerKind::Nested => "nested",
            LearnerKind::Flat => "flat",
        },
        s.preset.as_deref().unwrap_or("(custom)"),
        s.seed,
        s.steps,
        s.completions
    );
    println!("external reward per step, last 10% of training: {:.3}", s.reward_per_step);
    println!("external reward per step, greedy (10,000 steps): {:.3}", s.greedy_reward_per_step);
    if let Some(o) = s.optimum_reward_per_step {
        println!("optimum reward per step for these rules and world: {o:.3}");
    }
    if let Some(bu) = &s.bottom_up {
        println!(
            "largest bottom-up response at the start: blue light Q{} ({:+.2}), green light Q{} ({:+.2})",
            bu.blue.argmax, bu.blue.values[bu.blue.argmax], bu.green.argmax, bu.green.values[bu.green.argmax]
        );
    }
    if let Some(traces) = &s.traces {
        for t in traces {
            let cmds: Vec<String> =
                t.commands.iter().map(|c| format!("{}Q{}", "-".repeat(c.depth) + ">", c.choice)).collect();
            println!("trace Q{} {} ({} light, {} steps): {}", t.top, t.world, t.light.name(), t.steps, cmds.join(" "));
        }
    }
}
