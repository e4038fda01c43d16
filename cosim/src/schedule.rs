//! The order of `get` and `set` calls at one communication point.
//!
//! Nodes are "get output o of instance A" and "set input i of instance B". Edges:
//! a connection `A.o -> B.i` (get before set) and a declared direct feedthrough `B.i -> B.o`
//! (ModelStructure: output o depends on input i; no `dependencies` attribute means every input).
//!
//! **Gauss–Seidel** (default): each node gets a level, the longest path from a source; a get at
//! level L runs after every set it depends on. A cycle is an algebraic loop and is reported with
//! the variables on it. Nodes of one level, instance, direction and type become one batched
//! `fmi2Get*`/`fmi2Set*` call.
//!
//! **Jacobi**: every get first (outputs computed from the previous step's inputs), then every set,
//! as libcosim does; no loop can arise.

use std::collections::BTreeMap;

use crate::import::VarType;
use crate::scenario::Order;

/// A variable of an instance: (slave index, variable index in its ModelInfo).
pub type VarId = (usize, usize);

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Dir {
    Get,
    Set,
}

/// One batched call.
#[derive(Clone, Debug)]
pub struct Op {
    pub level: usize,
    pub slave: usize,
    pub dir: Dir,
    pub ty: VarType,
    pub vrs: Vec<u32>,
    /// Bus slot per value reference (where a get writes, where a set reads).
    pub slots: Vec<usize>,
    /// The variables, for error messages.
    pub vars: Vec<VarId>,
}

/// What the schedule is built from.
pub struct Graph<'a> {
    /// Outputs (and other variables) to read, with their bus slot and type.
    pub gets: Vec<(VarId, usize, VarType)>,
    /// Inputs to set: (input, bus slot it reads, type, the get node feeding it if any).
    pub sets: Vec<(VarId, usize, VarType, Option<usize>)>,
    /// For a get node (index into `gets`): the set nodes (indices into `sets`) it depends on.
    pub feedthrough: &'a dyn Fn(usize) -> Vec<usize>,
    /// Name of a variable, for messages.
    pub name: &'a dyn Fn(VarId) -> String,
    /// Value reference of a variable.
    pub vr: &'a dyn Fn(VarId) -> u32,
}

#[derive(Clone, Copy, PartialEq)]
enum Mark {
    New,
    Active,
    Done(usize),
}

/// Longest-path levels of the get nodes (even) and set nodes (odd) by depth-first search.
fn levels(g: &Graph<'_>) -> Result<(Vec<usize>, Vec<usize>), String> {
    let ng = g.gets.len();
    // node ids: gets 0..ng, sets ng..
    let mut mark = vec![Mark::New; ng + g.sets.len()];
    let preds = |n: usize| -> Vec<usize> {
        if n < ng {
            (g.feedthrough)(n).into_iter().map(|s| ng + s).collect()
        } else {
            g.sets[n - ng].3.into_iter().collect()
        }
    };
    // iterative DFS so that long chains do not overflow the stack
    for root in 0..mark.len() {
        if mark[root] != Mark::New {
            continue;
        }
        let mut stack: Vec<(usize, Vec<usize>)> = vec![(root, preds(root))];
        mark[root] = Mark::Active;
        while let Some((node, rest)) = stack.last_mut() {
            let node = *node;
            if let Some(p) = rest.pop() {
                match mark[p] {
                    Mark::Done(_) => {}
                    Mark::Active => {
                        // the cycle is the part of the stack from p to the top
                        let start = stack.iter().position(|(n, _)| *n == p).unwrap_or(0);
                        let mut names: Vec<String> =
                            stack[start..].iter().map(|(n, _)| if *n < ng { (g.name)(g.gets[*n].0) } else { (g.name)(g.sets[*n - ng].0) }).collect();
                        names.reverse();
                        names.push(names[0].clone());
                        return Err(format!("algebraic loop: {}", names.join(" -> ")));
                    }
                    Mark::New => {
                        mark[p] = Mark::Active;
                        stack.push((p, preds(p)));
                    }
                }
            } else {
                let level = preds(node)
                    .iter()
                    .map(|&p| match mark[p] {
                        Mark::Done(l) => l + 1,
                        _ => 0,
                    })
                    .max()
                    .unwrap_or(0);
                mark[node] = Mark::Done(level);
                stack.pop();
            }
        }
    }
    let level = |n: usize| match mark[n] {
        Mark::Done(l) => l,
        _ => 0,
    };
    Ok(((0..ng).map(level).collect(), (ng..mark.len()).map(level).collect()))
}

/// The batched calls in execution order.
pub fn build(g: &Graph<'_>, order: Order) -> Result<Vec<Op>, String> {
    let (get_level, set_level) = match order {
        Order::GaussSeidel => levels(g)?,
        Order::Jacobi => (vec![0; g.gets.len()], vec![1; g.sets.len()]),
    };
    let mut groups: BTreeMap<(usize, usize, Dir, u8), Op> = BTreeMap::new();
    let ty_key = |t: VarType| t as u8;
    let mut add = |level: usize, var: VarId, slot: usize, ty: VarType, dir: Dir, vr: u32| {
        let op = groups.entry((level, var.0, dir, ty_key(ty))).or_insert_with(|| Op {
            level,
            slave: var.0,
            dir,
            ty,
            vrs: Vec::new(),
            slots: Vec::new(),
            vars: Vec::new(),
        });
        op.vrs.push(vr);
        op.slots.push(slot);
        op.vars.push(var);
    };
    for (i, &(var, slot, ty)) in g.gets.iter().enumerate() {
        add(get_level[i], var, slot, ty, Dir::Get, (g.vr)(var));
    }
    for (i, &(var, slot, ty, _)) in g.sets.iter().enumerate() {
        add(set_level[i], var, slot, ty, Dir::Set, (g.vr)(var));
    }
    Ok(groups.into_values().collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn name(v: VarId) -> String {
        format!("{}.{}", ["plant", "ctrl", "motors"][v.0], v.1)
    }

    /// plant.y (0,0) -> ctrl.u (1,0); ctrl.y (1,1) feeds through from ctrl.u -> motors.u (2,0);
    /// motors.y (2,1) feeds through -> plant.u (0,1); plant.y has no feedthrough.
    #[test]
    fn chain_is_ordered_by_feedthrough() {
        let gets = vec![((0, 0), 0, VarType::Real), ((1, 1), 1, VarType::Real), ((2, 1), 2, VarType::Real)];
        let sets = vec![((1, 0), 0, VarType::Real, Some(0)), ((2, 0), 1, VarType::Real, Some(1)), ((0, 1), 2, VarType::Real, Some(2))];
        let ft = |g: usize| match g {
            1 => vec![0],
            2 => vec![1],
            _ => vec![],
        };
        let graph = Graph { gets, sets, feedthrough: &ft, name: &name, vr: &|v: VarId| v.1 as u32 };
        let ops = build(&graph, Order::GaussSeidel).unwrap();
        let seq: Vec<(usize, Dir, usize)> = ops.iter().map(|o| (o.slave, o.dir, o.level)).collect();
        assert_eq!(seq, vec![(0, Dir::Get, 0), (1, Dir::Set, 1), (1, Dir::Get, 2), (2, Dir::Set, 3), (2, Dir::Get, 4), (0, Dir::Set, 5)]);
        let jacobi = build(&graph, Order::Jacobi).unwrap();
        assert!(jacobi.iter().take(3).all(|o| o.dir == Dir::Get));
        assert!(jacobi.iter().skip(3).all(|o| o.dir == Dir::Set));
    }

    #[test]
    fn algebraic_loop_is_named() {
        // plant.y now feeds through from plant.u: a loop through all three
        let gets = vec![((0, 0), 0, VarType::Real), ((1, 1), 1, VarType::Real), ((2, 1), 2, VarType::Real)];
        let sets = vec![((1, 0), 0, VarType::Real, Some(0)), ((2, 0), 1, VarType::Real, Some(1)), ((0, 1), 2, VarType::Real, Some(2))];
        let ft = |g: usize| match g {
            0 => vec![2],
            1 => vec![0],
            _ => vec![1],
        };
        let graph = Graph { gets, sets, feedthrough: &ft, name: &name, vr: &|v: VarId| v.1 as u32 };
        let e = build(&graph, Order::GaussSeidel).unwrap_err();
        assert!(e.starts_with("algebraic loop: "), "{e}");
        for v in ["plant.0", "plant.1", "ctrl.0", "ctrl.1", "motors.0", "motors.1"] {
            assert!(e.contains(v), "{e}");
        }
        assert!(build(&graph, Order::Jacobi).is_ok());
    }
}
