//! The report's claims table (`nestedq::experiments::claims::rows`) against a
//! small run: every claim of docs/DESIGN.md §4 is listed, its counts are the per-run
//! checks' own, and the table does not depend on the order the records
//! arrived in.

use nestedq::config::Setting;
use nestedq::experiments::claims::{self, PRIMITIVES_MINUS_ONE};
use nestedq::experiments::runs::{Experiment, Results};
use nestedq::shapes;

const SCALE: f64 = 0.02;

#[test]
fn claims_table_lists_every_claim_with_the_checks_own_counts() {
    let r = Results::run_serial(&[1, 2], SCALE).unwrap();
    let rows = claims::rows(&r, Setting::PAPER_LITERAL);
    let claims: Vec<u8> = rows.iter().map(|x| x.claim).collect();
    for c in 1..=8 {
        assert!(claims.contains(&c), "claim {c} missing from {claims:?}");
    }
    assert_eq!(rows.len(), 12);
    for row in &rows {
        assert!(row.passed <= row.total, "{row:?}");
        assert_eq!(row.pass(), row.passed >= row.needed, "{row:?}");
    }
    let by = |claim: u8| rows.iter().filter(move |x| x.claim == claim).collect::<Vec<_>>();
    let prim = by(1)[0];
    assert_eq!(
        (prim.passed, prim.total, prim.needed),
        (r.eq16.iter().filter(|e| e.primitives_exact).count(), 2, PRIMITIVES_MINUS_ONE.need.of(2))
    );
    let spatial = by(2)[0];
    assert_eq!(spatial.passed, r.eq16.iter().filter(|e| e.mastery.spatial_first()).count());
    let unmastered = r.eq16.iter().filter(|e| e.mastery.q25.is_none()).count();
    let said = format!("Q25 in {unmastered}");
    assert_eq!(
        spatial.measured.contains("no mastery step"),
        r.eq16.iter().any(|e| e.mastery.steps().contains(&None)),
        "the row says when a skill has no mastery step: {}",
        spatial.measured
    );
    assert_eq!(unmastered > 0, spatial.measured.contains(&said), "and for how many seeds: {}", spatial.measured);
    let traces = by(3);
    assert_eq!(traces[0].total, 8, "four traces per seed");
    assert_eq!(traces[0].passed, r.eq16.iter().map(|e| shapes::functional_count(&e.summary)).sum::<usize>());
    assert_eq!(traces[2].passed, r.eq16.iter().map(|e| shapes::exact_count(&e.summary)).sum::<usize>());
    assert_eq!(traces[1].passed, r.eq16.iter().filter(|e| shapes::functional_count(&e.summary) == 4).count());
    assert_eq!(by(4)[0].passed, r.eq16.iter().filter(|e| claims::bottom_up_peaks(&e.summary)).count());
    let q5 = by(5)[0];
    assert_eq!(q5.passed, r.eq16.iter().filter(|e| claims::no_light_never_achieved(&e.summary)).count());
    assert_eq!(by(6)[0].passed, r.eq16.iter().filter(|e| claims::near_optimum(&e.summary)).count());
    let flat = by(6)[1];
    assert_eq!(flat.passed, r.flat.iter().filter(|f| claims::flat_fails(&f.summary)).count());
    let routes = by(7)[0];
    assert_eq!((routes.passed, routes.total, routes.needed), (r.routes.iter().filter(|x| x.built_on_9).count(), 2, 1));
    let faster = by(8)[0];
    let want = r.transfer.iter().zip(&r.scratch).filter(|(t, s)| t.window_reward > s.window_reward).count();
    assert_eq!(faster.passed, want);
    assert_eq!(by(8)[1].passed, r.transfer.iter().filter(|t| t.keeps_find_blue).count());
    for (row, claim) in rows.iter().zip(&claims::CLAIMS) {
        let per_seed = claim.pass.per_seed(&r);
        assert_eq!(per_seed.iter().map(|p| p.0).collect::<Vec<_>>(), [1, 2], "{row:?}: one entry per seed, in order");
        assert_eq!(row.passed, per_seed.iter().map(|p| p.1).sum::<usize>(), "{row:?}");
    }
}

#[test]
fn claims_table_does_not_depend_on_the_order_records_arrive_in() {
    let seeds = [2u64, 1];
    let mut records = Vec::new();
    for e in Experiment::ALL {
        for &s in &seeds {
            records.push(e.run(s, SCALE, Setting::PAPER_LITERAL).unwrap());
        }
    }
    let forward = claims::rows(&Results::collect(records.clone()), Setting::PAPER_LITERAL);
    records.reverse();
    let backward = claims::rows(&Results::collect(records), Setting::PAPER_LITERAL);
    assert_eq!(forward, backward);
    assert_eq!(forward, claims::rows(&Results::run_serial(&[1, 2], SCALE).unwrap(), Setting::PAPER_LITERAL));
}
