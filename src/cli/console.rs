//! Standard output for the subcommands: a reader that goes away (`| head`) silences the rest
//! instead of panicking; any other write error is kept for the exit status.

use std::fmt::Display;
use std::io::{ErrorKind, Write};

/// The console every subcommand prints to.
pub type Out = Console<std::io::Stdout>;

/// Where the subcommands print their reports.
pub struct Console<W: Write> {
    sink: W,
    state: State,
}

enum State {
    Open,
    /// The reader closed the pipe: later text is dropped.
    Closed,
    /// Another write error, reported when the command ends.
    Failed(std::io::Error),
}

impl Console<std::io::Stdout> {
    /// Standard output, locked for each write.
    pub fn stdout() -> Self {
        Console::new(std::io::stdout())
    }
}

impl<W: Write> Console<W> {
    /// A console writing to `sink`.
    pub fn new(sink: W) -> Self {
        Console {
            sink,
            state: State::Open,
        }
    }

    /// Writes `text` as it is.
    pub fn text(&mut self, text: impl Display) {
        if !matches!(self.state, State::Open) {
            return;
        }
        if let Err(e) = write!(self.sink, "{text}").and_then(|()| self.sink.flush()) {
            self.state = match e.kind() {
                ErrorKind::BrokenPipe => State::Closed,
                _ => State::Failed(e),
            };
        }
    }

    /// Writes `text` and a newline.
    pub fn line(&mut self, text: impl Display) {
        self.text(format_args!("{text}\n"));
    }

    /// An error for a write that failed other than by a closed pipe.
    pub fn finish(self) -> Result<(), String> {
        match self.state {
            State::Failed(e) => Err(format!("standard output: {e}")),
            State::Open | State::Closed => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Takes `room` bytes, then fails every write with `kind`.
    struct Pipe {
        taken: Vec<u8>,
        room: usize,
        kind: ErrorKind,
    }

    impl Write for Pipe {
        fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
            if self.taken.len() + buf.len() > self.room {
                return Err(self.kind.into());
            }
            self.taken.extend_from_slice(buf);
            Ok(buf.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }

    fn pipe(kind: ErrorKind) -> Pipe {
        Pipe {
            taken: Vec::new(),
            room: 6,
            kind,
        }
    }

    #[test]
    fn a_closed_pipe_drops_the_rest_quietly() {
        let mut pipe = pipe(ErrorKind::BrokenPipe);
        let mut console = Console::new(&mut pipe);
        console.line("first");
        console.line("second");
        console.text("third");
        assert!(console.finish().is_ok());
        assert_eq!(pipe.taken, b"first\n");
    }

    #[test]
    fn another_write_error_is_reported() {
        let mut pipe = pipe(ErrorKind::StorageFull);
        let mut console = Console::new(&mut pipe);
        console.line("first");
        console.line("second");
        let err = console.finish().unwrap_err();
        assert!(err.starts_with("standard output: "), "{err}");
    }
}
