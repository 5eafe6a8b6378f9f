//! DBSCAN against a brute-force reference: every pair's distance, core points joined
//! by union-find.

use perception::dbscan::{Dbscan, DbscanParams, NOISE};
use proptest::prelude::*;

struct Reference {
    core: Vec<bool>,
    /// Per core point, its component's representative.
    component: Vec<usize>,
    neighbours: Vec<Vec<usize>>,
}

fn find(parent: &mut [usize], mut i: usize) -> usize {
    while parent[i] != i {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    i
}

fn reference(points: &[[f64; 3]], params: &DbscanParams) -> Reference {
    let n = points.len();
    let eps2 = params.eps * params.eps;
    let d2 = |a: &[f64; 3], b: &[f64; 3]| (0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>();
    let neighbours: Vec<Vec<usize>> = (0..n)
        .map(|i| (0..n).filter(|&j| d2(&points[i], &points[j]) <= eps2).collect())
        .collect();
    let core: Vec<bool> = neighbours.iter().map(|nb| nb.len() >= params.min_points).collect();
    let mut parent: Vec<usize> = (0..n).collect();
    for i in 0..n {
        for &j in &neighbours[i] {
            if core[i] && core[j] {
                let (a, b) = (find(&mut parent, i), find(&mut parent, j));
                parent[a] = b;
            }
        }
    }
    let component = (0..n).map(|i| find(&mut parent, i)).collect();
    Reference {
        core,
        component,
        neighbours,
    }
}

fn check(points: &[[f64; 3]], params: &DbscanParams) -> Result<(), TestCaseError> {
    let mut db = Dbscan::default();
    let clusters = db.run(points, params);
    let labels = db.labels();
    let r = reference(points, params);
    let mut components: Vec<usize> = (0..points.len())
        .filter(|&i| r.core[i])
        .map(|i| r.component[i])
        .collect();
    components.sort_unstable();
    components.dedup();
    prop_assert_eq!(clusters, components.len());
    for i in 0..points.len() {
        let core_neighbours: Vec<usize> = r.neighbours[i].iter().copied().filter(|&j| r.core[j]).collect();
        if r.core[i] {
            // Core points share a label exactly when they share a component.
            for j in (0..points.len()).filter(|&j| r.core[j]) {
                prop_assert_eq!(labels[i] == labels[j], r.component[i] == r.component[j], "{} {}", i, j);
            }
        } else if core_neighbours.is_empty() {
            prop_assert_eq!(labels[i], NOISE, "point {} is noise", i);
        } else {
            // A border point joins the cluster of one of its core neighbours.
            prop_assert!(
                core_neighbours.iter().any(|&j| labels[j] == labels[i]),
                "border point {}",
                i
            );
        }
        prop_assert!(labels[i] == NOISE || (labels[i] as usize) < clusters);
    }
    Ok(())
}

fn point(extent: f64) -> impl Strategy<Value = [f64; 3]> {
    let random = [-extent..extent, -extent..extent, -extent..extent];
    // Lattice points a quarter metre apart sit exactly on cell edges and exactly eps apart.
    let lattice = (-4i32..4, -4i32..4, -2i32..2).prop_map(|(x, y, z)| [x, y, z].map(|v| f64::from(v) * 0.25));
    prop_oneof![random, lattice]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn matches_the_brute_force_reference(
        points in prop::collection::vec(point(1.0), 0..160),
        eps in prop_oneof![Just(0.25), 0.05f64..0.5],
        min_points in 1usize..8,
    ) {
        check(&points, &DbscanParams { eps, min_points })?;
    }

    #[test]
    fn far_apart_coordinates_and_tiny_eps_match_too(
        points in prop::collection::vec(point(1e4), 0..60),
        min_points in 1usize..3,
    ) {
        check(&points, &DbscanParams { eps: 1e-3, min_points })?;
    }
}

#[test]
fn clustering_is_deterministic_and_independent_of_reuse() {
    let points: Vec<[f64; 3]> = (0..500)
        .map(|i| {
            let t = f64::from(i);
            [(t * 0.37).sin() * 2.0, (t * 0.11).cos() * 2.0, (t * 0.05).sin()]
        })
        .collect();
    let params = DbscanParams {
        eps: 0.3,
        min_points: 4,
    };
    let mut reused = Dbscan::default();
    reused.run(&points[..100], &params);
    reused.run(&points, &params);
    let mut fresh = Dbscan::default();
    fresh.run(&points, &params);
    assert_eq!(reused.labels(), fresh.labels());
    check(&points, &params).unwrap();
}
