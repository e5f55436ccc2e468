//! Which value does each system parameter connector hold, and which component parameters receive
//! it? A system parameter connector ([`crate::system::SystemParameter`]) holds the value that wins
//! among:
//!
//! - a `--set` naming it ("world", "Sub.world"): the last one given wins over everything below;
//! - the ParameterBindings naming it: its own system's ("world") or an enclosing system's
//!   ("Sub.world"); the outermost wins (SSP: bindings at a higher level of the hierarchy take
//!   precedence), two at one level are refused;
//! - the value of the enclosing system's parameter connector connected to it, which counts at the
//!   level (or `--set`) that value was given at.
//!
//! Every component variable connected to it is offered that value (a parameter, of the
//! connector's declared type if it declares one); one without a value leaves them at their FMU
//! start values, with a warning. Components fed by one connector (directly or through nested
//! systems' connectors) count as connected for the shared-parameter check.

use super::starts::{parse_value, Offer};
use super::{lookup, Problem};
use crate::fmu::Fmu;
use crate::system::{Origin, ParameterLink, System};
use model_description::Causality;

/// How a value was given: `--set` (its position among the start values) or bound at a depth.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Rank {
    Set(usize),
    Bound(usize),
}

impl Rank {
    /// Whether a value given this way wins over one given the `other` way.
    fn beats(self, other: Rank) -> bool {
        match (self, other) {
            (Rank::Set(i), Rank::Set(j)) => i > j,
            (Rank::Set(_), Rank::Bound(_)) => true,
            (Rank::Bound(_), Rank::Set(_)) => false,
            (Rank::Bound(d), Rank::Bound(e)) => d < e,
        }
    }
}

/// The value a system parameter connector holds, and where it was given.
#[derive(Clone, Debug)]
struct Held {
    value: String,
    rank: Rank,
    origin: Origin,
}

/// What the system parameter connectors give: offers for component variables, and the components
/// each topmost connector feeds (its component slots).
pub(super) struct Propagation {
    pub offers: Vec<Offer>,
    pub groups: Vec<Vec<usize>>,
}

/// Resolves every system parameter connector's value and offers it to the component variables
/// connected to it.
pub(super) fn propagate(system: &System, fmus: &[Fmu], problems: &mut Vec<Problem>) -> Propagation {
    let n = system.parameters.len();
    let mut solver = Solver {
        system,
        held: vec![None; n],
        state: vec![State::Open; n],
        problems,
    };
    for p in 0..n {
        solver.value(p);
    }
    let mut offers = Vec::new();
    let mut groups: Vec<Vec<usize>> = vec![Vec::new(); n];
    for link in &system.parameter_links {
        let Some(slot) = system.component_index(&link.to_element) else {
            if system
                .parameter(&join(&link.to_element, &link.to_connector))
                .is_none()
            {
                solver.problem(
                    &link.origin,
                    format!("connection names unknown element {:?}", link.to_element),
                );
            }
            continue;
        };
        let Some(from) = system.parameter(&link.from) else {
            continue;
        };
        match offer(system, fmus, link, from, slot, solver.held.get(from)) {
            Ok(o) => {
                if let Some(g) = groups.get_mut(solver.top(from)) {
                    g.push(slot);
                }
                offers.push(o);
            }
            Err(m) => solver.problem(&link.origin, m),
        }
    }
    Propagation { offers, groups }
}

/// The offer of `link` (from system parameter connector `from`) to variable `link.to_connector`
/// of component `slot`.
fn offer(
    system: &System,
    fmus: &[Fmu],
    link: &ParameterLink,
    from: usize,
    slot: usize,
    held: Option<&Option<Held>>,
) -> Result<Offer, String> {
    let target = lookup(system, fmus, slot, &link.to_connector)?;
    if target.causality != Causality::Parameter {
        return Err(format!(
            "{} has causality {:?}; system parameter connector {:?} gives values to parameters",
            target.qualified, target.causality, link.from
        ));
    }
    let declared = system
        .parameters
        .get(from)
        .and_then(|p| p.connector.type_name.as_ref());
    if let Some(t) = declared {
        if *t != format!("{:?}", target.base) {
            return Err(format!(
                "system parameter connector {:?} is declared {t} but gives a value to {} of type {:?}",
                link.from, target.qualified, target.base
            ));
        }
    }
    let (value, origin) = match held.and_then(Option::as_ref) {
        Some(h) => (
            Some(parse_value(target.base, &h.value).map_err(|e| format!("{}: {e}", link.from))?),
            h.origin.clone(),
        ),
        None => {
            log::warn!(
                "{}: system parameter connector {:?} has no value: {} keeps its start value",
                link.origin,
                link.from,
                target.qualified
            );
            (None, link.origin.clone())
        }
    };
    Ok(Offer {
        target,
        value,
        origin,
        via: Some((link.from.clone(), link.origin.clone())),
        described: true,
    })
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum State {
    Open,
    Visiting,
    Done,
}

/// Resolves connector values depth first (a connector's value may come from the enclosing one's).
struct Solver<'a> {
    system: &'a System,
    held: Vec<Option<Held>>,
    state: Vec<State>,
    problems: &'a mut Vec<Problem>,
}

impl Solver<'_> {
    fn problem(&mut self, origin: &Origin, message: String) {
        self.problems.push(Problem {
            origin: origin.clone(),
            message,
        });
    }

    /// The links into parameter connector `p` (from an enclosing system's parameter connector).
    fn incoming(&self, p: usize) -> Vec<&'_ ParameterLink> {
        let Some(name) = self.system.parameters.get(p).map(|sp| sp.qualified()) else {
            return Vec::new();
        };
        self.system
            .parameter_links
            .iter()
            .filter(|l| join(&l.to_element, &l.to_connector) == name)
            .collect()
    }

    /// The connector at the top of the chain of links that ends at `p`.
    fn top(&self, p: usize) -> usize {
        let mut at = p;
        for _ in 0..self.system.parameters.len() {
            let up = self
                .incoming(at)
                .first()
                .and_then(|l| self.system.parameter(&l.from));
            match up {
                Some(u) => at = u,
                None => break,
            }
        }
        at
    }

    /// Resolves connector `p` (once; cycles and conflicts are problems).
    fn value(&mut self, p: usize) {
        match self.state.get(p) {
            Some(State::Open) => {}
            Some(State::Visiting) => {
                let (name, origin) = self.name_and_origin(p);
                self.problem(
                    &origin,
                    format!("the connections between system parameter connectors form a cycle through {name:?}"),
                );
                return;
            }
            _ => return,
        }
        if let Some(s) = self.state.get_mut(p) {
            *s = State::Visiting;
        }
        let mut given = self.given(p);
        let incoming: Vec<ParameterLink> = self.incoming(p).into_iter().cloned().collect();
        if let [_, _, ..] = incoming.as_slice() {
            let (name, _) = self.name_and_origin(p);
            let lines: Vec<String> = incoming.iter().map(|l| l.origin.to_string()).collect();
            let origin = incoming
                .first()
                .map(|l| l.origin.clone())
                .unwrap_or_default();
            self.problem(
                &origin,
                format!(
                    "system parameter connector {name:?} is connected from {} connections ({})",
                    incoming.len(),
                    lines.join(", ")
                ),
            );
        } else if let Some(from) = incoming
            .first()
            .and_then(|l| self.system.parameter(&l.from))
        {
            self.value(from);
            if let Some(Some(h)) = self.held.get(from) {
                given.push(h.clone());
            }
        }
        let best = self.best(p, given);
        if let Some(h) = self.held.get_mut(p) {
            *h = best;
        }
        if let Some(s) = self.state.get_mut(p) {
            *s = State::Done;
        }
    }

    /// The values given to connector `p` itself: `--set`s and bindings.
    fn given(&self, p: usize) -> Vec<Held> {
        let (name, _) = self.name_and_origin(p);
        let set = self
            .system
            .start_values
            .iter()
            .enumerate()
            .filter(|(_, s)| super::starts::qualified(s) == name)
            .map(|(i, s)| Held {
                value: s.value.clone(),
                rank: Rank::Set(i),
                origin: s.origin.clone(),
            });
        let bound = self
            .system
            .parameter_values
            .iter()
            .filter(|v| v.parameter == name)
            .map(|v| Held {
                value: v.value.clone(),
                rank: Rank::Bound(v.depth),
                origin: v.origin.clone(),
            });
        set.chain(bound).collect()
    }

    /// The winner among `given` (module documentation); two bound at one level are a problem.
    fn best(&mut self, p: usize, given: Vec<Held>) -> Option<Held> {
        for (i, g) in given.iter().enumerate() {
            let twin = given
                .get(i + 1..)
                .into_iter()
                .flatten()
                .find(|h| h.rank == g.rank && matches!(g.rank, Rank::Bound(_)));
            if let Some(h) = twin {
                let (name, _) = self.name_and_origin(p);
                let message = format!(
                    "system parameter connector {name:?} is given two values at one level: {:?} at {} and {:?} at {}",
                    g.value, g.origin, h.value, h.origin
                );
                self.problem(&h.origin, message);
            }
        }
        given
            .into_iter()
            .reduce(|best, g| if g.rank.beats(best.rank) { g } else { best })
    }

    fn name_and_origin(&self, p: usize) -> (String, Origin) {
        self.system.parameters.get(p).map_or_else(
            || (String::new(), Origin::default()),
            |sp| (sp.qualified(), sp.connector.origin.clone()),
        )
    }
}

fn join(element: &str, connector: &str) -> String {
    if element.is_empty() {
        connector.to_owned()
    } else {
        format!("{element}.{connector}")
    }
}

#[cfg(test)]
mod tests {
    use super::Rank;

    #[test]
    fn set_beats_bound_the_last_set_and_the_outermost_binding_win() {
        assert!(Rank::Set(0).beats(Rank::Bound(0)));
        assert!(Rank::Set(2).beats(Rank::Set(1)));
        assert!(!Rank::Set(1).beats(Rank::Set(2)));
        assert!(Rank::Bound(0).beats(Rank::Bound(1)));
        assert!(!Rank::Bound(1).beats(Rank::Set(0)));
        assert!(!Rank::Bound(1).beats(Rank::Bound(1)));
    }
}
