//! The report's figures as SVG (plotters' SVG backend writes text as `<text>`
//! elements, so no font library is needed): Figs. 5–7, the structure graph of
//! Fig. 8a, nested vs flat reward, and the §3.3 transfer curve.

use std::path::Path;

use nestedq::choices::{self, PRIMITIVES};
use nestedq::experiments::aggregate::{self, Spread};
use nestedq::experiments::claims::{FIND_BLUE, FIND_GREEN, POSITION_0, POSITION_14};
use nestedq::experiments::runs::{self, Experiment, Results};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// A figure the report shows: its file name and caption.
pub struct Figure {
    pub file: String,
    pub title: String,
    pub caption: String,
}

const BLUE: RGBColor = RGBColor(31, 119, 180);
const GREEN: RGBColor = RGBColor(44, 160, 44);
const ORANGE: RGBColor = RGBColor(255, 127, 14);
const PURPLE: RGBColor = RGBColor(148, 103, 189);
const GREY: RGBColor = RGBColor(150, 150, 150);
const TEAL: RGBColor = RGBColor(23, 190, 207);
const PINK: RGBColor = RGBColor(227, 119, 194);
const BROWN: RGBColor = RGBColor(140, 86, 75);
const OLIVE: RGBColor = RGBColor(188, 189, 34);
/// One colour per row of `Setting::ALL`, in its order, and its name for captions.
const SETTING_COLOURS: [RGBColor; 8] = [ORANGE, BLUE, GREEN, PURPLE, TEAL, PINK, BROWN, OLIVE];
const SETTING_COLOUR_NAMES: [&str; 8] = ["orange", "blue", "green", "purple", "teal", "pink", "brown", "olive"];
const FONT: &str = "sans-serif";

type Res<T> = Result<T, String>;

fn err<E: std::fmt::Display>(file: &str) -> impl Fn(E) -> String + '_ {
    move |e| format!("figure {file}: {e}")
}

/// Renders with `draw` into an SVG string and writes it to `dir/file`.
fn render(
    dir: &Path,
    file: &str,
    size: (u32, u32),
    draw: impl FnOnce(&DrawingArea<SVGBackend, plotters::coord::Shift>) -> Res<()>,
) -> Res<()> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(err(file))?;
        draw(&root)?;
        root.present().map_err(err(file))?;
    }
    std::fs::write(dir.join(file), svg).map_err(|e| format!("{}: {e}", dir.join(file).display()))
}

/// "250k", "1M": step counts on axes.
fn steps_label(x: f64) -> String {
    if x.abs() >= 1e6 {
        format!("{}M", trim(x / 1e6))
    } else if x.abs() >= 1e3 {
        format!("{}k", trim(x / 1e3))
    } else {
        format!("{x:.0}")
    }
}

fn trim(v: f64) -> String {
    let s = format!("{v:.2}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// One curve with its band across seeds (mean ± sd).
struct Series {
    label: String,
    color: RGBColor,
    points: Vec<(f64, Spread)>,
}

fn series(label: impl Into<String>, color: RGBColor, band: Vec<(u64, Option<Spread>)>) -> Series {
    Series { label: label.into(), color, points: band.into_iter().filter_map(|(x, s)| Some((x as f64, s?))).collect() }
}

/// A line chart of `series` with bands, plus labelled horizontal reference lines.
fn band_chart(
    dir: &Path,
    file: &str,
    title: &str,
    y_desc: &str,
    x_desc: &str,
    series: &[Series],
    references: &[(String, f64)],
) -> Res<()> {
    let pts = series.iter().flat_map(|s| s.points.iter());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for (x, s) in pts {
        x0 = x0.min(*x);
        x1 = x1.max(*x);
        y0 = y0.min(s.mean - s.sd);
        y1 = y1.max(s.mean + s.sd);
    }
    for (_, r) in references {
        y0 = y0.min(*r);
        y1 = y1.max(*r);
    }
    if !x0.is_finite() {
        return Err(format!("figure {file}: no data to plot"));
    }
    if x1 <= x0 {
        x1 = x0 + 1.0;
    }
    let pad = ((y1 - y0) * 0.05).max(0.05);
    let (y0, y1) = (y0 - pad, y1 + pad);
    render(dir, file, (900, 520), |root| {
        let mut chart = ChartBuilder::on(root)
            .caption(title, (FONT, 20))
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(64)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err(file))?;
        chart
            .configure_mesh()
            .x_desc(x_desc)
            .y_desc(y_desc)
            .x_label_formatter(&|x| steps_label(*x))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(err(file))?;
        for (label, r) in references {
            chart
                .draw_series(LineSeries::new([(x0, *r), (x1, *r)], GREY.stroke_width(1)))
                .map_err(err(file))?
                .label(label.clone())
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], GREY.stroke_width(1)));
        }
        for s in series {
            let mut poly: Vec<(f64, f64)> = s.points.iter().map(|(x, p)| (*x, p.mean + p.sd)).collect();
            poly.extend(s.points.iter().rev().map(|(x, p)| (*x, p.mean - p.sd)));
            chart.draw_series(std::iter::once(Polygon::new(poly, s.color.mix(0.2).filled()))).map_err(err(file))?;
        }
        for s in series {
            let c = s.color;
            chart
                .draw_series(LineSeries::new(s.points.iter().map(|(x, p)| (*x, p.mean)), c.stroke_width(2)))
                .map_err(err(file))?
                .label(s.label.clone())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font((FONT, 14))
            .draw()
            .map_err(err(file))?;
        Ok(())
    })
}

/// A sequential colour scale (dark purple → teal → yellow) for `t` in [0, 1].
fn scale(t: f64) -> RGBColor {
    let stops = [(68.0, 1.0, 84.0), (33.0, 145.0, 140.0), (253.0, 231.0, 37.0)];
    let t = t.clamp(0.0, 1.0) * 2.0;
    let (a, b, f) = if t < 1.0 { (stops[0], stops[1], t) } else { (stops[1], stops[2], t - 1.0) };
    let mix = |p: f64, q: f64| (p + (q - p) * f).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Columns of the Fig. 5 heat map (buckets are merged down to this many).
const FIG5_COLUMNS: usize = 64;

/// Fig. 5: every choice's performance over time, mean over seeds, as a heat
/// map (the paper's 3-D plot seen from above: choice × time, colour = performance).
fn fig5(dir: &Path, r: &Results) -> Res<Figure> {
    let file = "fig5_performance_all_choices.svg";
    let nc = r.eq16.first().map_or(0, |e| e.performance.len());
    let bands: Vec<Vec<(u64, Option<Spread>)>> = (0..nc).map(|u| aggregate::performance_band(&r.eq16, u)).collect();
    let len = bands.iter().map(Vec::len).max().unwrap_or(0);
    let per = len.div_ceil(FIG5_COLUMNS).max(1);
    let end = r.eq16.first().map_or(1, |e| e.summary.steps).max(1) as f64;
    // Cells: (choice, x0, x1, mean), merging `per` buckets by plain mean of the seed means.
    let mut cells = Vec::new();
    for (u, b) in bands.iter().enumerate() {
        for (k, chunk) in b.chunks(per).enumerate() {
            let vals: Vec<f64> = chunk.iter().filter_map(|(_, s)| s.map(|s| s.mean)).collect();
            let x0 = chunk[0].0 as f64;
            let x1 = b.get((k + 1) * per).map_or(end, |p| p.0 as f64);
            if let Some(s) = Spread::of(&vals) {
                cells.push((u, x0, x1, s.mean));
            }
        }
    }
    if cells.is_empty() {
        return Err(format!("figure {file}: no data to plot"));
    }
    let lo = cells.iter().map(|c| c.3).fold(f64::INFINITY, f64::min).max(-20.0);
    let hi = cells.iter().map(|c| c.3).fold(f64::NEG_INFINITY, f64::max).max(lo + 1.0);
    render(dir, file, (980, 620), |root| {
        let (main, bar) = root.split_horizontally(860);
        let mut chart = ChartBuilder::on(&main)
            .caption("Fig. 5: performance of every choice over time (eq16, mean over seeds)", (FONT, 18))
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(56)
            .build_cartesian_2d(0.0..end, 0.0..nc as f64)
            .map_err(err(file))?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("steps")
            .y_desc("choice")
            .y_labels(nc)
            .y_label_formatter(&|y| format!("Q{}", y.floor() as usize))
            .x_label_formatter(&|x| steps_label(*x))
            .draw()
            .map_err(err(file))?;
        chart
            .draw_series(cells.iter().map(|&(u, x0, x1, m)| {
                Rectangle::new([(x0, u as f64), (x1, u as f64 + 1.0)], scale((m - lo) / (hi - lo)).filled())
            }))
            .map_err(err(file))?;
        // The colour scale.
        let mut cb = ChartBuilder::on(&bar)
            .margin_top(44)
            .margin_bottom(56)
            .margin_right(8)
            .y_label_area_size(48)
            .build_cartesian_2d(0.0..1.0, lo..hi)
            .map_err(err(file))?;
        cb.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_desc("performance (r returned)")
            .draw()
            .map_err(err(file))?;
        let steps = 40;
        cb.draw_series((0..steps).map(|i| {
            let a = lo + (hi - lo) * i as f64 / steps as f64;
            let b = lo + (hi - lo) * (i + 1) as f64 / steps as f64;
            Rectangle::new([(0.0, a), (1.0, b)], scale(i as f64 / steps as f64).filled())
        }))
        .map_err(err(file))?;
        Ok(())
    })?;
    Ok(Figure {
        file: file.into(),
        title: "Fig. 5: performance of all choices over time".into(),
        caption: format!(
            "Mean over {} seeds of the performance (the reward a choice returned to its caller) per time bucket, Q0–Q{} from bottom to top; colours are clamped below at {lo:.1}. Primitives (Q0–Q4) stay at −1.0; skills start low (aborted searches) and rise as they are mastered.",
            r.eq16.len(),
            nc.saturating_sub(1)
        ),
    })
}

/// Fig. 6: the selected skills Q9, Q10, Q11, Q25 with a band across seeds.
fn fig6(dir: &Path, r: &Results) -> Res<Figure> {
    let file = "fig6_selected_skills.svg";
    let pick = [(POSITION_0, ORANGE), (POSITION_14, PURPLE), (FIND_BLUE, BLUE), (FIND_GREEN, GREEN)];
    let s: Vec<Series> = pick
        .iter()
        .map(|&(u, c)| series(format!("Q{u} {}", choices::description(u)), c, aggregate::performance_band(&r.eq16, u)))
        .collect();
    band_chart(dir, file, "Fig. 6: selected skills (eq16, mean ± sd over seeds)", "performance", "steps", &s, &[])?;
    Ok(Figure {
        file: file.into(),
        title: "Fig. 6: selected skills".into(),
        caption: format!(
            "Performance of the spatial skills Q11, Q25 and the find-panel skills Q9, Q10 over time: mean over {} seeds, band ± one standard deviation.",
            r.eq16.len()
        ),
    })
}

/// Fig. 7: bottom-up responses B^u in the start state under (a) blue and (b)
/// green light, mean ± sd over seeds.
fn fig7(dir: &Path, r: &Results) -> Res<Figure> {
    let file = "fig7_bottom_up.svg";
    let nc = r.eq16.first().map_or(0, |e| e.performance.len());
    let values = |blue: bool| -> Vec<Option<Spread>> {
        (0..nc)
            .map(|u| {
                let v: Vec<f64> = r
                    .eq16
                    .iter()
                    .filter_map(|e| {
                        e.summary.bottom_up.as_ref().map(|b| if blue { b.blue.values[u] } else { b.green.values[u] })
                    })
                    .collect();
                Spread::of(&v)
            })
            .collect()
    };
    let panels =
        [(true, "(a) blue signal light on", BLUE, FIND_BLUE), (false, "(b) green signal light on", GREEN, FIND_GREEN)];
    let data: Vec<Vec<Option<Spread>>> = panels.iter().map(|p| values(p.0)).collect();
    let (mut lo, mut hi) = (0.0f64, 0.0f64);
    for s in data.iter().flatten().flatten() {
        lo = lo.min(s.mean - s.sd);
        hi = hi.max(s.mean + s.sd);
    }
    if data.iter().flatten().all(Option::is_none) {
        return Err(format!("figure {file}: no data to plot"));
    }
    let (lo, hi) = (lo - 0.3, hi + 0.3);
    render(dir, file, (1000, 460), |root| {
        let areas = root.split_evenly((1, 2));
        for ((area, (_, title, colour, peak)), vals) in areas.iter().zip(panels).zip(&data) {
            let mut chart = ChartBuilder::on(area)
                .caption(format!("Fig. 7{title}"), (FONT, 17))
                .margin(10)
                .x_label_area_size(40)
                .y_label_area_size(48)
                .build_cartesian_2d(0.0..nc as f64, lo..hi)
                .map_err(err(file))?;
            chart
                .configure_mesh()
                .disable_x_mesh()
                .x_desc("choice u")
                .y_desc("bottom-up response B(x, u)")
                .x_labels(nc / 2)
                .x_label_formatter(&|x| format!("{}", x.floor() as usize))
                .draw()
                .map_err(err(file))?;
            chart
                .draw_series(vals.iter().enumerate().filter_map(|(u, s)| {
                    let s = (*s)?;
                    let c = if u == peak {
                        colour
                    } else if u < PRIMITIVES {
                        GREY
                    } else {
                        RGBColor(120, 120, 160)
                    };
                    Some(Rectangle::new([(u as f64 + 0.15, 0.0), (u as f64 + 0.85, s.mean)], c.filled()))
                }))
                .map_err(err(file))?;
            chart
                .draw_series(vals.iter().enumerate().filter_map(|(u, s)| {
                    let s = (*s)?;
                    let x = u as f64 + 0.5;
                    Some(PathElement::new(vec![(x, s.mean - s.sd), (x, s.mean + s.sd)], BLACK.stroke_width(1)))
                }))
                .map_err(err(file))?;
            chart.draw_series(LineSeries::new([(0.0, 0.0), (nc as f64, 0.0)], BLACK)).map_err(err(file))?;
        }
        Ok(())
    })?;
    Ok(Figure {
        file: file.into(),
        title: "Fig. 7: bottom-up responses".into(),
        caption: format!(
            "B of every choice in the start state (cell 10) under each light, mean over {} seeds with ± sd whiskers; Q9 (find blue panel) is coloured blue, Q10 (find green panel) green. The paper's peaks: Q9 under blue, Q10 under green.",
            r.eq16.len()
        ),
    })
}

/// The structure graph (Fig. 8a) of one seed: who invoked whom in a greedy
/// rollout, drawn in layers by call depth; edges used less than 1% as often
/// as the most used one are left out.
fn fig8a(dir: &Path, r: &Results, typical: usize) -> Res<Figure> {
    let file = "fig8a_structure.svg";
    let rec = r.eq16.get(typical).ok_or_else(|| format!("figure {file}: no eq16 run"))?;
    let st = &rec.structure;
    let max = st.edges.iter().map(|e| e.count).max().unwrap_or(0);
    let edges: Vec<_> = st.edges.iter().filter(|e| e.count * 100 >= max).collect();
    if edges.is_empty() {
        return Err(format!("figure {file}: no edges to draw"));
    }
    // Layers: the top level at 0, each choice at its shallowest depth among kept edges.
    let mut depth: std::collections::BTreeMap<usize, usize> = std::collections::BTreeMap::new();
    for _ in 0..8 {
        for e in &edges {
            let d = e.parent.map_or(Some(1), |p| depth.get(&p).map(|d| d + 1));
            if let Some(d) = d {
                let slot = depth.entry(e.child).or_insert(d);
                *slot = (*slot).min(d);
            }
        }
    }
    // Primitives all sit in one bottom row, below the deepest skill.
    let bottom = depth.iter().filter(|(u, _)| **u >= PRIMITIVES).map(|(_, d)| *d).max().unwrap_or(0) + 1;
    for (u, d) in depth.iter_mut() {
        if *u < PRIMITIVES {
            *d = bottom;
        }
    }
    let layers = depth.values().copied().max().unwrap_or(1);
    let pos = |u: Option<usize>| -> (f64, f64) {
        match u {
            None => (0.5, 0.93),
            Some(u) => {
                let d = depth[&u];
                let row: Vec<usize> = depth.iter().filter(|&(_, &e)| e == d).map(|(&c, _)| c).collect();
                let i = row.iter().position(|&c| c == u).unwrap_or(0);
                ((i as f64 + 0.5) / row.len() as f64, 0.93 - 0.85 * d as f64 / layers as f64)
            }
        }
    };
    render(dir, file, (960, 620), |root| {
        let mut chart = ChartBuilder::on(root)
            .caption(format!("Fig. 8a: emergent structure, seed {} (greedy, {} steps)", rec.seed, st.steps), (FONT, 18))
            .margin(16)
            .build_cartesian_2d(-0.02..1.02, 0.0..1.0)
            .map_err(err(file))?;
        let lmax = (max as f64).ln().max(1.0);
        chart
            .draw_series(edges.iter().filter(|e| e.parent.is_none_or(|p| depth.contains_key(&p))).map(|e| {
                let (a, b) = (pos(e.parent), pos(Some(e.child)));
                let w = 1 + (4.0 * (e.count as f64).ln().max(0.0) / lmax).round() as u32;
                PathElement::new(vec![a, b], RGBColor(90, 90, 90).mix(0.7).stroke_width(w))
            }))
            .map_err(err(file))?;
        let style = TextStyle::from((FONT, 13).into_font()).pos(Pos::new(HPos::Center, VPos::Center));
        let small = TextStyle::from((FONT, 10).into_font()).pos(Pos::new(HPos::Center, VPos::Top));
        let mut nodes: Vec<Option<usize>> = vec![None];
        nodes.extend(depth.keys().map(|&u| Some(u)));
        for u in nodes {
            let p = pos(u);
            let colour = match u {
                None => BLACK,
                Some(FIND_BLUE) => BLUE,
                Some(FIND_GREEN) => GREEN,
                Some(c) if c < PRIMITIVES => GREY,
                Some(_) => ORANGE,
            };
            chart.draw_series(std::iter::once(Circle::new(p, 17, colour.filled()))).map_err(err(file))?;
            chart.draw_series(std::iter::once(Circle::new(p, 14, WHITE.filled()))).map_err(err(file))?;
            let label = u.map_or("top".to_string(), |c| format!("Q{c}"));
            chart.draw_series(std::iter::once(Text::new(label, p, style.clone()))).map_err(err(file))?;
            if let Some(c) = u {
                chart
                    .draw_series(std::iter::once(Text::new(choices::description(c), (p.0, p.1 - 0.045), small.clone())))
                    .map_err(err(file))?;
            }
        }
        Ok(())
    })?;
    Ok(Figure {
        file: file.into(),
        title: "Fig. 8a: the structure graph".into(),
        caption: format!(
            "Which choice invoked which during {} greedy steps of seed {} (the typical seed of the trace tables), learning frozen; line width grows with the log of the use count; {} edges shown (those used at least 1% as often as the most used).",
            st.steps,
            rec.seed,
            edges.len()
        ),
    })
}

/// Nested vs flat external reward per step over time on `eq16`.
fn nested_vs_flat(dir: &Path, r: &Results) -> Res<Figure> {
    let file = "reward_nested_vs_flat.svg";
    let nested: Vec<_> = r.eq16.iter().map(|e| &e.reward).collect();
    let flat: Vec<_> = r.flat.iter().map(|e| &e.reward).collect();
    let s = vec![
        series("nested", BLUE, aggregate::reward_band(&nested)),
        series("flat Q-learning", ORANGE, aggregate::reward_band(&flat)),
    ];
    let opt: Vec<(String, f64)> = r
        .eq16
        .iter()
        .find_map(|e| e.summary.optimum_reward_per_step)
        .map(|o| (format!("optimum {o:.3}"), o))
        .into_iter()
        .collect();
    band_chart(
        dir,
        file,
        "External reward per step, eq16: nested vs flat (mean ± sd)",
        "reward per step",
        "steps",
        &s,
        &opt,
    )?;
    Ok(Figure {
        file: file.into(),
        title: "Nested vs flat reward over time".into(),
        caption: format!(
            "Mean external reward per primitive step in each 1/{} of training, while learning (exploration on), over {} seeds; band ± sd. The grey line is the optimum.",
            runs::CURVE_POINTS,
            r.eq16.len()
        ),
    })
}

/// §3.3: reward over the `eq18` phase after `eq17`, against `eq18` from scratch.
fn transfer(dir: &Path, r: &Results) -> Res<Figure> {
    let file = "transfer_vs_scratch.svg";
    let t: Vec<_> = r.transfer.iter().map(|e| &e.reward).collect();
    let s: Vec<_> = r.scratch.iter().map(|e| &e.reward).collect();
    let series = vec![
        series("eq18 after eq17 (transfer)", GREEN, aggregate::reward_band(&t)),
        series("eq18 from scratch", ORANGE, aggregate::reward_band(&s)),
    ];
    band_chart(
        dir,
        file,
        "§3.3: learning eq18 after eq17 vs from scratch (mean ± sd)",
        "reward per step",
        "steps of eq18",
        &series,
        &eq18_optimum(),
    )?;
    Ok(Figure {
        file: file.into(),
        title: "§3.3 transfer against learning from scratch".into(),
        caption: format!(
            "External reward per step over the eq18 task, counted from its start: after first learning eq17 on the same learner, and from scratch; {} seeds, band ± sd. Claim 8 compares the first tenth.",
            r.transfer.len()
        ),
    })
}

/// The optimum of `eq18` as a reference line.
fn eq18_optimum() -> Vec<(String, f64)> {
    let c = Experiment::Scratch.config(1, 1.0, nestedq::config::Setting::PAPER_LITERAL);
    nestedq::optimum::optimal_reward_per_step(&c.world, &c.phases[0].rules)
        .ok()
        .map(|o| (format!("optimum {o:.3}"), o))
        .into_iter()
        .collect()
}

/// Writes every figure into `dir`; `typical` is the index of the seed the
/// structure graph shows.
pub fn write_all(dir: &Path, r: &Results, typical: usize) -> Res<Vec<Figure>> {
    Ok(vec![
        fig5(dir, r)?,
        fig6(dir, r)?,
        fig7(dir, r)?,
        fig8a(dir, r, typical)?,
        nested_vs_flat(dir, r)?,
        transfer(dir, r)?,
    ])
}

/// `reproduce --beyond`: each seed's steps to threshold, per world and
/// setting, on a log axis, with the median marked.
pub fn beyond_steps(
    dir: &Path,
    outcomes: &[nestedq::experiments::beyond::SeedOutcome],
    rows: &[nestedq::experiments::beyond::Row],
    schedule: nestedq::experiments::beyond::Schedule,
) -> Res<Figure> {
    use nestedq::config::Setting;
    let file = "beyond_steps_to_threshold.svg";
    let lo = outcomes.iter().map(|o| o.steps_to_threshold()).min().unwrap_or(1).max(1) as f64 / 1.5;
    let hi = schedule.budget as f64 * 1.5;
    let n = rows.len();
    render(dir, file, (900, 90 + 34 * n as u32), |root| {
        let mut chart = ChartBuilder::on(root)
            .caption("Training steps until the greedy policy is near the optimum", (FONT, 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(250)
            .build_cartesian_2d((lo..hi).log_scale(), -0.5..n as f64 - 0.5)
            .map_err(err(file))?;
        let label = |y: &f64| {
            let i = y.round() as usize;
            rows.get(n.wrapping_sub(1).wrapping_sub(i))
                .filter(|_| (y - y.round()).abs() < 1e-9)
                .map_or(String::new(), |r| format!("{}, {}", r.world.name(), r.setting.name()))
        };
        chart
            .configure_mesh()
            .disable_y_mesh()
            .y_labels(n)
            .y_label_formatter(&label)
            .x_label_formatter(&|x| steps_label(*x))
            .x_desc("steps (log scale); seeds that never got there sit at their budget")
            .label_style((FONT, 13))
            .draw()
            .map_err(err(file))?;
        let colour = |s: Setting| {
            SETTING_COLOURS[Setting::ALL.iter().position(|&t| t == s).unwrap_or(0) % SETTING_COLOURS.len()]
        };
        for (i, r) in rows.iter().enumerate() {
            let y = (n - 1 - i) as f64;
            let seeds: Vec<_> = outcomes.iter().filter(|o| o.world == r.world && o.setting == r.setting).collect();
            let k = seeds.len().max(1) as f64;
            chart
                .draw_series(seeds.iter().enumerate().map(|(j, o)| {
                    // A small vertical jitter by seed index, so equal values stay visible.
                    let dy = (j as f64 / k - 0.5) * 0.5;
                    Circle::new((o.steps_to_threshold() as f64, y + dy), 3, colour(r.setting).mix(0.6).filled())
                }))
                .map_err(err(file))?;
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(r.steps[1], y - 0.4), (r.steps[1], y + 0.4)],
                    BLACK.stroke_width(2),
                )))
                .map_err(err(file))?;
        }
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(schedule.budget as f64, -0.5), (schedule.budget as f64, n as f64 - 0.5)],
                GREY.stroke_width(1),
            )))
            .map_err(err(file))?;
        Ok(())
    })?;
    Ok(Figure {
        file: file.into(),
        title: "Steps to a near-optimal greedy policy".into(),
        caption: format!(
            "One dot per seed ({}), the black tick the median; the grey line is the budget.",
            Setting::ALL
                .iter()
                .zip(SETTING_COLOUR_NAMES)
                .map(|(s, c)| format!("{c} {}", s.name()))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    })
}
