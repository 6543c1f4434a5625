//! `--csv`: the trajectory as comma-separated values, streamed while the simulation runs.
//!
//! Columns: `time,sample,<state>,cell,command,u_<input>…,env_<input>…,rank`. A sample row
//! (`sample` = k) is the position `v_k` as the game sees it: the state `ξ(kτ)`, its cell
//! `y_k` (a cell code), the command `u_k` that moved the robot there (its index and input
//! vector; empty at sample 0), the inputs `x_k` (0/1) and the goal pursued. With
//! `every_step`, the rows of each integration step between samples follow too (`sample`
//! empty): the state, the cell holding it (empty outside the grid), the command being applied
//! `u_{k+1}`, the inputs `x_{k+1}` it answers, and the rank `r_k`. The integration step that
//! ends at a sample is that sample's row. Cyclic coordinates are wrapped into `[-π, π)`.

use super::World;
use super::run::{Sample, Step};
use std::io::{self, Write};

/// Writes the rows of one simulation.
pub struct CsvWriter<'w, 'a, W: Write> {
    world: &'w World<'a>,
    out: W,
    every_step: bool,
}

impl<'w, 'a, W: Write> CsvWriter<'w, 'a, W> {
    /// Writes the header.
    ///
    /// # Errors
    /// Writing to `out`.
    pub fn new(world: &'w World<'a>, mut out: W, every_step: bool) -> io::Result<Self> {
        let mut header: Vec<String> = vec!["time".into(), "sample".into()];
        header.extend(world.grid.axes.iter().map(|a| a.name.to_string()));
        header.push("cell".into());
        header.push("command".into());
        header.extend(world.grid.input_names.iter().map(|n| format!("u_{n}")));
        header.extend(world.task.inputs.iter().map(|n| format!("env_{n}")));
        header.push("rank".into());
        writeln!(out, "{}", header.join(","))?;
        Ok(CsvWriter {
            world,
            out,
            every_step,
        })
    }

    /// The row of sample 0.
    ///
    /// # Errors
    /// Writing to `out`.
    pub fn start(&mut self, s: &Sample) -> io::Result<()> {
        self.sample(s)
    }

    /// The rows of one step (its end sample; with `every_step`, each integration step).
    ///
    /// # Errors
    /// Writing to `out`.
    pub fn step(&mut self, step: &Step) -> io::Result<()> {
        if self.every_step {
            let w = self.world;
            let count = step.path.len() / step.dim.max(1);
            let mut state = Vec::with_capacity(step.dim);
            for (i, (t, p)) in step.points().enumerate() {
                if i + 1 == count {
                    break;
                }
                state.clear();
                state.extend_from_slice(p);
                let cell = w.grid.cell_of(&state);
                w.wrap(&mut state);
                let fields = Fields {
                    time: t,
                    sample: None,
                    state: &state,
                    cell,
                    position: &step.to.position,
                    rank: step.from.rank,
                };
                self.row(&fields)?;
            }
        }
        self.sample(&step.to)
    }

    /// Flushes and returns the writer.
    ///
    /// # Errors
    /// Flushing `out`.
    pub fn finish(mut self) -> io::Result<W> {
        self.out.flush()?;
        Ok(self.out)
    }

    fn sample(&mut self, s: &Sample) -> io::Result<()> {
        let fields = Fields {
            time: s.time,
            sample: Some(s.k),
            state: &s.state,
            cell: Some(s.position[self.world.layout.cell]),
            position: &s.position,
            rank: s.rank,
        };
        self.row(&fields)
    }

    fn row(&mut self, f: &Fields<'_>) -> io::Result<()> {
        let w = self.world;
        let mut cols: Vec<String> = vec![
            format!("{:.3}", f.time),
            f.sample.map(|k| k.to_string()).unwrap_or_default(),
        ];
        cols.extend(f.state.iter().map(|v| format!("{v:.6}")));
        cols.push(f.cell.map(|c| c.to_string()).unwrap_or_default());
        let command = f.position[w.layout.command];
        match w.grid.inputs.get(command as usize) {
            Some(input) => {
                cols.push(command.to_string());
                cols.extend(input.iter().map(|v| format!("{v:.6}")));
            }
            None => cols.extend(std::iter::repeat_n(
                String::new(),
                1 + w.grid.input_names.len(),
            )),
        }
        cols.extend(
            w.inputs_of(f.position)
                .into_iter()
                .map(|b| u8::from(b).to_string()),
        );
        cols.push(f.rank.to_string());
        writeln!(self.out, "{}", cols.join(","))
    }
}

/// The columns of one row.
struct Fields<'s> {
    time: f64,
    sample: Option<usize>,
    state: &'s [f64],
    cell: Option<u32>,
    position: &'s [u32],
    rank: usize,
}
