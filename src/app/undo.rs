//! Undo and redo of the simulation: each step is the whole [`Sim`] as it was before the
//! change (model, drive, ground, options, control mode, tension rule, or the scene loaded),
//! so that undo restores it exactly, with its stored solution (nothing is solved again).
//!
//! One gesture is one step: the commands of one drag, one held key or one typed value
//! coalesce while the pointer button or a key stays down (and in the frame it is
//! released, since a panel's command is applied in the next frame).

use super::command::Command;
use super::sim::Sim;

/// At most this many steps are kept (the oldest is dropped).
pub const MAX_STEPS: usize = 100;

/// Which change a command is, for coalescing a gesture (`None`: not undoable).
#[must_use]
pub fn kind(c: &Command) -> Option<String> {
    Some(match c {
        Command::SetControl(_) => "control".to_owned(),
        Command::SetGround { .. } => "ground".to_owned(),
        Command::SetTension(_) => "tension".to_owned(),
        Command::SetMode(_) => "mode".to_owned(),
        Command::SetSoil(_) => "soil".to_owned(),
        Command::SetVehicle(_) => "vehicle".to_owned(),
        Command::SetOptions(_) => "options".to_owned(),
        Command::UseLibrary(_) => "library".to_owned(),
        // Each edit its own step (a blend typed in is one value).
        Command::EditGround(e) => format!("ground {e:?}"),
        Command::SetParam { key, .. } => format!("param {key}"),
        Command::LoadScene(_) | Command::LoadDefaultScene | Command::ConfirmLoad => {
            "scene".to_owned()
        }
        _ => return None,
    })
}

/// What an undo step must change to be one: a command that changed none of it (a
/// refused value) leaves no step.
#[derive(Clone, Debug, PartialEq)]
struct Fingerprint {
    params: crate::model::Parameters,
    control: super::command::Control,
    mode: super::command::Mode,
    scene_drive: bool,
    generation: u64,
}

impl Fingerprint {
    fn of(s: &Sim) -> Self {
        Self {
            params: s.model().parameters(),
            control: s.control(),
            mode: s.mode(),
            scene_drive: s.transient().scene_drive,
            generation: s.generation(),
        }
    }
}

/// The undo and redo stacks.
#[derive(Default)]
pub struct Undo {
    back: Vec<Sim>,
    forward: Vec<Sim>,
    /// The kind of the last step and whether its gesture is still held.
    open: Option<String>,
    /// A pointer button or key was down in the last frame.
    held_before: bool,
    /// ... in this frame or the last one: the open gesture goes on.
    recent: bool,
}

impl Undo {
    /// Steps that can be undone and redone.
    #[must_use]
    pub fn depth(&self) -> [usize; 2] {
        [self.back.len(), self.forward.len()]
    }

    /// Called once per frame with whether a pointer button or a key is down: a gesture
    /// ends in the frame after everything was released.
    pub fn frame(&mut self, held: bool) {
        self.recent = held || self.held_before;
        self.held_before = held;
        if !self.recent {
            self.open = None;
        }
    }

    /// Runs `apply` (which changes `sim` by the command of kind `kind`) and keeps the
    /// earlier simulation as an undo step, unless the command continues the gesture of
    /// the last step or changed nothing.
    pub fn record(&mut self, sim: &mut Sim, kind: String, apply: impl FnOnce(&mut Sim)) {
        let continues = self.open.as_ref() == Some(&kind) && self.recent;
        if continues {
            apply(sim);
            return;
        }
        let before = sim.clone();
        let print = Fingerprint::of(sim);
        apply(sim);
        if Fingerprint::of(sim) == print {
            return;
        }
        self.back.push(before);
        if self.back.len() > MAX_STEPS {
            self.back.remove(0);
        }
        self.forward.clear();
        self.open = Some(kind);
    }

    /// The simulation before the last step (`current` goes on the redo stack).
    pub fn undo(&mut self, current: &Sim) -> Option<Sim> {
        let s = self.back.pop()?;
        self.forward.push(current.clone());
        self.open = None;
        Some(s)
    }

    /// The simulation the last undo left (`current` goes back on the undo stack).
    pub fn redo(&mut self, current: &Sim) -> Option<Sim> {
        let s = self.forward.pop()?;
        self.back.push(current.clone());
        self.open = None;
        Some(s)
    }
}
