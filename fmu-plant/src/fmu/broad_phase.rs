//! Is the broad phase of a restored state one that rapier can step? A saved state carries rapier's
//! broad-phase tree (parry's `Bvh`) as it was, so that a restored run continues bit for bit: the
//! tree's shape decides the order in which pairs are found, and so the order of the contacts in the
//! solver. Rebuilding it on restore would change that order. But parry trusts the tree's indices
//! (a child, a parent, a leaf's slot) and indexes with them; the fuzzer's find
//! (`fuzz/regressions/fmu_state/cableplant-bvh-index-out-of-bounds`) is a state whose tree sends a
//! leaf to a node that does not exist, so the next step panicked in parry. This check refuses such a
//! tree at fmi2SetFMUstate, before it reaches a step.
//!
//! parry keeps the tree's fields private, so they are read from the broad phase's own serde form
//! (the first field of rapier's `BroadPhaseBvh`), mirrored by [`Tree`]. A change of that layout in
//! rapier or parry makes every valid state fail this check (the restore tests show it), never pass
//! a bad one unread.

use rapier3d_f64::prelude::DefaultBroadPhase;
use serde::Deserialize;

/// parry's `Bvh`, field for field as serde writes it (bincode 1.3, fixed-width integers).
#[derive(Deserialize)]
struct Tree {
    /// Wide nodes: a left and a right child each; node 0 is the root.
    nodes: Vec<[Node; 2]>,
    /// Per wide node, the side of the wide node that points at it (`Slot`).
    parents: Vec<u64>,
    /// Per leaf key (the collider's index), the slot holding that leaf.
    leaf_node_indices: SlotMap,
    /// The incremental optimizer's frame and start counters (any value is valid).
    _optimization: (u32, u32),
    /// Wide nodes freed by removals, reused by later insertions.
    free_wide_nodes: Vec<u32>,
}

/// parry's `BvhNode`: an AABB (m, world frame), the children (a wide node's index, or the leaf's
/// key for a leaf) and the packed leaf count and change flags.
#[derive(Deserialize)]
struct Node {
    mins: [f64; 3],
    children: u32,
    maxs: [f64; 3],
    data: u32,
}

/// parry's `VecMap<BvhNodeIndex>`.
#[derive(Deserialize)]
struct SlotMap {
    n: u64,
    v: Vec<Option<u64>>,
}

impl Node {
    /// The leaf count packed below parry's two flag bits.
    fn leaf_count(&self) -> u32 {
        self.data & 0x3fff_ffff
    }

    fn is_leaf(&self) -> bool {
        self.leaf_count() == 1
    }

    fn is_finite(&self) -> bool {
        self.mins.iter().chain(&self.maxs).all(|x| x.is_finite())
    }
}

/// parry's `BvhNodeIndex`: a wide node's index and the side (right = 1) in one number.
fn slot(wide: usize, right: bool) -> u64 {
    ((wide as u64) << 1) | u64::from(right)
}

/// `Err` saying what is wrong if rapier could index out of the broad phase's tree or loop in it.
pub fn check(broad_phase: &DefaultBroadPhase) -> Result<(), String> {
    let bytes = bincode::serialize(broad_phase).map_err(|e| format!("broad phase: {e}"))?;
    // The tree is the broad phase's first field; the pairs after it are read by rapier with
    // lookups that cannot fail.
    let tree: Tree = bincode::deserialize(&bytes).map_err(|e| format!("broad phase: {e}"))?;
    tree.check().map_err(|e| format!("broad phase tree: {e}"))
}

impl Tree {
    fn check(&self) -> Result<(), String> {
        let reached = match self.nodes.first() {
            None => Vec::new(),
            Some([left, right]) if right.leaf_count() == 0 => {
                // One leaf: it is the root's left child and nothing else is reached.
                if !left.is_leaf() || !left.is_finite() {
                    return Err("a one-leaf tree whose leaf is not one".into());
                }
                self.leaf_at(left.children, slot(0, false))?;
                let mut reached = vec![false; self.nodes.len()];
                reached.iter_mut().take(1).for_each(|r| *r = true);
                reached
            }
            Some(_) => self.walk()?,
        };
        let leaves = self.leaf_node_indices.v.iter().flatten().count();
        if self.leaf_node_indices.n != leaves as u64 {
            return Err(format!(
                "{leaves} leaves listed, counted as {}",
                self.leaf_node_indices.n
            ));
        }
        // Every listed leaf is one the walk reached at its slot (the walk checked the converse).
        for (key, at) in self.leaf_node_indices.v.iter().enumerate() {
            if let Some(at) = at {
                let (wide, right) = (*at >> 1, *at & 1 == 1);
                let node = usize::try_from(wide)
                    .ok()
                    .and_then(|w| self.nodes.get(w).zip(reached.get(w)))
                    .filter(|(_, seen)| **seen)
                    .map(|([left, r], _)| if right { r } else { left });
                match node {
                    Some(n) if n.is_leaf() && u64::from(n.children) == key as u64 => {}
                    _ => return Err(format!("leaf {key} listed at slot {at}, not there")),
                }
            }
        }
        for &free in &self.free_wide_nodes {
            if reached.get(free as usize) != Some(&false) {
                return Err(format!("free node {free} is in the tree or out of it"));
            }
        }
        Ok(())
    }

    /// Depth first from the root: each child in range, reached once, its parent recorded, its
    /// leaf count the sum of its children's, every leaf listed at its slot. The wide nodes reached.
    fn walk(&self) -> Result<Vec<bool>, String> {
        let mut reached = vec![false; self.nodes.len()];
        let mut stack = vec![0usize];
        while let Some(wide) = stack.pop() {
            let seen = reached
                .get_mut(wide)
                .ok_or(format!("node {wide} out of range"))?;
            if *seen {
                return Err(format!("node {wide} reached twice"));
            }
            *seen = true;
            let pair = self
                .nodes
                .get(wide)
                .ok_or(format!("node {wide} out of range"))?;
            for (side, node) in pair.iter().enumerate() {
                let at = slot(wide, side == 1);
                if !node.is_finite() {
                    return Err(format!("slot {at}: a box that is not finite"));
                }
                if node.is_leaf() {
                    self.leaf_at(node.children, at)?;
                    continue;
                }
                let child = node.children as usize;
                let below = self
                    .nodes
                    .get(child)
                    .ok_or(format!("slot {at}: child {child} out of range"))?;
                let [l, r] = below;
                let sum = l.leaf_count().checked_add(r.leaf_count());
                if node.leaf_count() == 0 || sum != Some(node.leaf_count()) {
                    return Err(format!("slot {at}: leaf count unlike its children's"));
                }
                if self.parents.get(child) != Some(&at) {
                    return Err(format!("node {child}: parent is not slot {at}"));
                }
                stack.push(child);
            }
        }
        Ok(reached)
    }

    /// The leaf of key `key` is listed at slot `at`.
    fn leaf_at(&self, key: u32, at: u64) -> Result<(), String> {
        match self.leaf_node_indices.v.get(key as usize) {
            Some(Some(listed)) if *listed == at => Ok(()),
            _ => Err(format!("leaf {key} at slot {at} is not listed there")),
        }
    }
}
