//! In which order do the components step (Gauss-Seidel), and where are the algebraic loops
//! (cycles of direct feedthrough through the connections and ModelStructure dependencies)?

use super::{VarRef, Wire};
use crate::fmu::Fmu;
use crate::graph::strongly_connected;
use model_description::Unknown;
use std::collections::HashMap;

/// Components ordered so that each comes after the components it reads from, where the connection
/// graph allows it (cycles are broken in declaration order).
pub(super) fn gauss_seidel_order(n: usize, wires: &[Wire]) -> Vec<usize> {
    let mut edges = vec![Vec::new(); n];
    for w in wires {
        if w.from.slot != w.to.slot {
            if let Some(e) = edges.get_mut(w.from.slot) {
                e.push(w.to.slot);
            }
        }
    }
    strongly_connected(n, &edges)
        .into_iter()
        .flatten()
        .collect()
}

/// Cycles of direct feedthrough: output -> (connection) -> input -> (ModelStructure dependency) -> output.
/// An output without a `dependencies` attribute depends on every input (FMI 2.0 Section 2.2.8).
pub(super) fn algebraic_loops(fmus: &[Fmu], wires: &[Wire]) -> Vec<Vec<String>> {
    let mut ids: HashMap<(usize, u32), usize> = HashMap::new();
    let mut names: Vec<String> = Vec::new();
    let mut node = |v: &VarRef, ids: &mut HashMap<(usize, u32), usize>| {
        *ids.entry((v.slot, v.index)).or_insert_with(|| {
            names.push(v.qualified.clone());
            names.len() - 1
        })
    };
    let mut pairs = Vec::new();
    for w in wires {
        let a = node(&w.from, &mut ids);
        let b = node(&w.to, &mut ids);
        pairs.push((a, b));
    }
    let mut edges = vec![Vec::new(); names.len()];
    for (a, b) in pairs {
        if let Some(e) = edges.get_mut(a) {
            e.push(b);
        }
    }
    // Each node's ModelStructure entry, found once (a linear search per wire and node made this
    // cubic: 18 million instructions for the closed loop's 150 wires).
    let unknowns: Vec<((usize, u32), usize, Option<&Unknown>)> = ids
        .iter()
        .map(|(&(slot, index), &node)| ((slot, index), node, output_unknown(fmus, slot, index)))
        .collect();
    for w in wires {
        let Some(&input) = ids.get(&(w.to.slot, w.to.index)) else {
            continue;
        };
        for &((slot, _), output, unknown) in &unknowns {
            if slot == w.to.slot && unknown.is_some_and(|u| depends_on(u, w.to.index)) {
                if let Some(e) = edges.get_mut(input) {
                    e.push(output);
                }
            }
        }
    }
    strongly_connected(names.len(), &edges)
        .into_iter()
        .filter(|c| c.len() > 1)
        .map(|c| {
            c.into_iter()
                .filter_map(|i| names.get(i).cloned())
                .collect()
        })
        .collect()
}

/// The ModelStructure entry of output `output` (a 1-based ModelVariables index) of component
/// `slot`; an output not listed there depends on nothing.
fn output_unknown(fmus: &[Fmu], slot: usize, output: u32) -> Option<&Unknown> {
    fmus.get(slot)?
        .description
        .model_structure
        .outputs
        .iter()
        .find(|u| u.index == output)
}

/// Whether the output of `unknown` depends on input `input` (1-based index).
fn depends_on(unknown: &Unknown, input: u32) -> bool {
    unknown
        .dependencies
        .as_ref()
        .is_none_or(|d| d.contains(&input))
}
