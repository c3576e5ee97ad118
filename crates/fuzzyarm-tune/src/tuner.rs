//! The search: argmin's Nelder-Mead over the scaled coordinates, one iteration per step, with
//! graded penalties for infeasible points and restarts around the best with smaller simplices.

use crate::error::TuneError;
use crate::evaluate::{Evaluation, current_values, evaluate};
use crate::spec::TuneSpec;
use argmin::core::{CostFunction, Error as ArgminError, IterState, Problem, Solver, State};
use argmin::solver::neldermead::NelderMead;
use fuzzyarm_core::config::Config;
use serde::{Deserialize, Serialize};
use std::cell::RefCell;

/// Where a tuning stands.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Progress {
    pub evaluations: usize,
    pub max_evaluations: usize,
    /// The best feasible cost so far (infinite while none is feasible).
    pub best_cost: f64,
    pub finished: bool,
}

/// Penalty scale for infeasible points: above every feasible cost of the search.
const INFEASIBLE: f64 = 1e6;
/// Simplex sizes (in scaled coordinates) of the first search and of each restart.
const SIMPLEX_SIZES: [f64; 4] = [0.25, 0.12, 0.06, 0.03];
/// A search stops when its simplex's costs agree to this fraction of the start's cost.
const COST_TOLERANCE: f64 = 1e-4;

struct Record {
    evaluations: usize,
    best: Option<Evaluation>,
}

/// The objective argmin minimises: the scaled point's configuration, run and judged.
struct Objective<'a> {
    base: &'a Config,
    spec: &'a TuneSpec,
    /// The feasible cost scale: penalties sit above `INFEASIBLE` times it.
    scale: f64,
    record: &'a RefCell<Record>,
}

impl Objective<'_> {
    fn objective(&self, evaluation: &Evaluation) -> f64 {
        if evaluation.feasible {
            return evaluation.cost;
        }
        // Graded, so the simplex can walk back to feasibility.
        let violation = if evaluation.divergence.is_some() {
            1e3
        } else {
            evaluation.violation
        };
        INFEASIBLE * self.scale * (1.0 + violation)
    }
}

impl CostFunction for Objective<'_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, x: &Vec<f64>) -> Result<f64, ArgminError> {
        let values: Vec<f64> = self
            .spec
            .parameters
            .iter()
            .zip(x)
            .map(|(p, &x)| p.value(x))
            .collect();
        let mut record = self.record.borrow_mut();
        record.evaluations += 1;
        let evaluation = match evaluate(self.base, self.spec, &values) {
            Ok(evaluation) => evaluation,
            // A point the document rejects (none should: ranges sit inside the checks).
            Err(_) => return Ok(INFEASIBLE * self.scale * 1e3),
        };
        let objective = self.objective(&evaluation);
        let better = evaluation.feasible
            && record
                .best
                .as_ref()
                .is_none_or(|best| !best.feasible || evaluation.cost < best.cost);
        if better || record.best.is_none() {
            record.best = Some(evaluation);
        }
        Ok(objective)
    }
}

type SearchState = IterState<Vec<f64>, (), (), (), (), f64>;

/// A tuning in progress: the start, the best so far, and the search.
pub struct Tuner {
    base: Config,
    spec: TuneSpec,
    start: Evaluation,
    record: RefCell<Record>,
    scale: f64,
    /// Index into [`SIMPLEX_SIZES`] of the search under way.
    round: usize,
    search: Option<(NelderMead<Vec<f64>, f64>, SearchState)>,
    finished: bool,
}

impl Tuner {
    /// Checks the spec against `base`, and evaluates the start (the configuration as given).
    pub fn new(base: &Config, spec: TuneSpec) -> Result<Self, TuneError> {
        base.validate()
            .map_err(|e| TuneError::Start(e.to_string()))?;
        if spec.parameters.is_empty() {
            return Err(TuneError::Start("no parameters to tune".into()));
        }
        if let Some(robust) = &spec.robust {
            robust.plant_values()?;
            // A tuned field that is uncertain too would be overwritten on every plant.
            let uncertain = |path: &str| {
                robust
                    .uncertainty
                    .parameters
                    .iter()
                    .any(|u| u.path.split('[').next() == Some(path))
            };
            if let Some(parameter) = spec.parameters.iter().find(|p| uncertain(&p.path)) {
                return Err(TuneError::Parameter {
                    path: parameter.path.clone(),
                    message: "is uncertain too: tune a gain, or leave the field certain".into(),
                });
            }
        }
        let values = current_values(base, &spec)?;
        let start = evaluate(base, &spec, &values).map_err(TuneError::Start)?;
        if spec.cost.worst(&start.metrics).is_none() {
            return Err(TuneError::Cost {
                cost: spec.cost.key.to_string(),
                message: format!("{} does not measure it", spec.controller),
            });
        }
        for limit in &spec.limits {
            if (limit.metric.values)(&start.metrics).is_none() {
                return Err(TuneError::Limit {
                    limit: limit.to_string(),
                    message: format!("{} does not measure {}", spec.controller, limit.metric.key),
                });
            }
        }
        let scale = if start.cost.is_finite() && start.cost > 0.0 {
            start.cost
        } else {
            1.0
        };
        let best = start.feasible.then(|| start.clone());
        Ok(Self {
            base: base.clone(),
            spec,
            start,
            record: RefCell::new(Record {
                evaluations: 1,
                best,
            }),
            scale,
            round: 0,
            search: None,
            finished: false,
        })
    }

    pub fn start(&self) -> &Evaluation {
        &self.start
    }

    /// The best feasible evaluation so far (the start if it was feasible and nothing beat it).
    pub fn best(&self) -> Option<Evaluation> {
        self.record
            .borrow()
            .best
            .clone()
            .filter(|best| best.feasible)
    }

    pub fn progress(&self) -> Progress {
        let record = self.record.borrow();
        Progress {
            evaluations: record.evaluations,
            max_evaluations: self.spec.max_evaluations,
            best_cost: record
                .best
                .as_ref()
                .filter(|b| b.feasible)
                .map_or(f64::INFINITY, |b| b.cost),
            finished: self.finished,
        }
    }

    /// One Nelder-Mead iteration (a few runs; the first call of a search evaluates its simplex).
    /// Returns the progress; `finished` once the budget is spent or the smallest simplex has
    /// converged.
    pub fn step(&mut self) -> Progress {
        if self.finished || self.record.borrow().evaluations >= self.spec.max_evaluations {
            self.finished = true;
            return self.progress();
        }
        let objective = Objective {
            base: &self.base,
            spec: &self.spec,
            scale: self.scale,
            record: &self.record,
        };
        let mut problem = Problem::new(objective);
        let searching = match self.search.take() {
            Some((mut solver, state)) => match solver.next_iter(&mut problem, state) {
                Ok((state, _)) => {
                    let converged =
                        Solver::<Objective<'_>, SearchState>::terminate(&mut solver, &state)
                            .terminated()
                            || state.get_best_cost() <= 0.0;
                    (!converged).then_some((solver, state))
                }
                Err(_) => None,
            },
            None => {
                let size = SIMPLEX_SIZES[self.round];
                let centre: Vec<f64> = self.centre();
                let simplex = simplex_around(&centre, size);
                let solver = NelderMead::new(simplex)
                    .with_sd_tolerance(COST_TOLERANCE * self.scale)
                    .ok();
                solver.and_then(|mut solver| {
                    solver
                        .init(&mut problem, IterState::new())
                        .ok()
                        .map(|(state, _)| (solver, state))
                })
            }
        };
        match searching {
            Some(search) => self.search = Some(search),
            None => {
                // This search converged: the next one restarts around the best, smaller.
                self.round += 1;
                if self.round >= SIMPLEX_SIZES.len() {
                    self.finished = true;
                }
            }
        }
        if self.record.borrow().evaluations >= self.spec.max_evaluations {
            self.finished = true;
        }
        self.progress()
    }

    /// Steps until finished, calling `report` after each iteration; `report` returning false
    /// cancels (the best so far is kept).
    pub fn run(&mut self, mut report: impl FnMut(&Progress) -> bool) -> Progress {
        loop {
            let progress = self.step();
            if !report(&progress) || progress.finished {
                return progress;
            }
        }
    }

    /// The scaled coordinates of the best point so far, or of the start.
    fn centre(&self) -> Vec<f64> {
        let record = self.record.borrow();
        let values = record
            .best
            .as_ref()
            .filter(|b| b.feasible)
            .map_or(&self.start.values, |b| &b.values);
        self.spec
            .parameters
            .iter()
            .zip(values)
            .map(|(p, &v)| p.coordinate(v))
            .collect()
    }
}

/// `centre` and one vertex per axis, `size` away, stepping inwards from an edge of [0, 1].
fn simplex_around(centre: &[f64], size: f64) -> Vec<Vec<f64>> {
    let mut simplex = vec![centre.to_vec()];
    for axis in 0..centre.len() {
        let mut vertex = centre.to_vec();
        vertex[axis] = if centre[axis] + size <= 1.0 {
            centre[axis] + size
        } else {
            centre[axis] - size
        };
        simplex.push(vertex);
    }
    simplex
}
