//! Character-level scanning of RON text: trivia, literals and identifiers, with the line and
//! column of the cursor. Malformed text is consumed without panicking.

/// A position in RON text and the tokens that can be skipped from it.
pub(crate) struct Cursor {
    chars: Vec<char>,
    pos: usize,
    /// 1-based line of the cursor.
    pub line: u32,
    /// 1-based column of the cursor, in characters.
    pub column: u32,
}

impl Cursor {
    pub fn new(src: &str) -> Self {
        Cursor {
            chars: src.chars().collect(),
            pos: 0,
            line: 1,
            column: 1,
        }
    }

    /// Characters consumed so far; equal before and after a step that made no progress.
    pub fn offset(&self) -> usize {
        self.pos
    }

    pub fn peek(&self) -> Option<char> {
        self.chars.get(self.pos).copied()
    }

    pub fn peek_at(&self, ahead: usize) -> Option<char> {
        self.chars.get(self.pos + ahead).copied()
    }

    pub fn bump(&mut self) -> Option<char> {
        let c = self.peek()?;
        self.pos += 1;
        if c == '\n' {
            self.line += 1;
            self.column = 1;
        } else {
            self.column += 1;
        }
        Some(c)
    }

    /// Whitespace, line comments and (nested) block comments.
    pub fn skip_trivia(&mut self) {
        loop {
            match (self.peek(), self.peek_at(1)) {
                (Some(c), _) if c.is_whitespace() => {
                    self.bump();
                }
                (Some('/'), Some('/')) => {
                    while let Some(c) = self.bump() {
                        if c == '\n' {
                            break;
                        }
                    }
                }
                (Some('/'), Some('*')) => self.skip_block_comment(),
                _ => return,
            }
        }
    }

    fn skip_block_comment(&mut self) {
        let mut depth = 0usize;
        while let Some(c) = self.peek() {
            match (c, self.peek_at(1)) {
                ('/', Some('*')) => {
                    depth += 1;
                    self.bump();
                    self.bump();
                }
                ('*', Some('/')) => {
                    self.bump();
                    self.bump();
                    depth -= 1;
                    if depth == 0 {
                        return;
                    }
                }
                _ => {
                    self.bump();
                }
            }
        }
    }

    /// `#![enable(...)]` and similar attributes before the root value.
    pub fn skip_attribute(&mut self) {
        let mut depth = 0usize;
        while let Some(c) = self.bump() {
            match c {
                '[' => depth += 1,
                ']' => {
                    depth = depth.saturating_sub(1);
                    if depth == 0 {
                        return;
                    }
                }
                _ => {}
            }
        }
    }

    /// Whether a raw string (`r"`, `r#"`, ...) starts `ahead` characters after the cursor.
    pub fn raw_string_ahead(&self, ahead: usize) -> bool {
        let mut i = ahead;
        while self.peek_at(i) == Some('#') {
            i += 1;
        }
        self.peek_at(i) == Some('"')
    }

    /// Consumes a quoted string with escapes and returns its contents, escapes decoded.
    pub fn string(&mut self) -> String {
        self.bump();
        let mut text = String::new();
        while let Some(c) = self.bump() {
            match c {
                '"' => break,
                '\\' => {
                    if let Some(e) = self.bump() {
                        text.push(unescape(e));
                    }
                }
                c => text.push(c),
            }
        }
        text
    }

    /// Consumes `#*"..."#*` after the `r`.
    pub fn raw_string(&mut self) -> String {
        let mut hashes = 0usize;
        while self.peek() == Some('#') {
            hashes += 1;
            self.bump();
        }
        self.bump();
        let mut text = String::new();
        while let Some(c) = self.bump() {
            if c == '"' && (0..hashes).all(|i| self.peek_at(i) == Some('#')) {
                for _ in 0..hashes {
                    self.bump();
                }
                break;
            }
            text.push(c);
        }
        text
    }

    pub fn char_literal(&mut self) {
        self.bump();
        while let Some(c) = self.bump() {
            match c {
                '\'' => break,
                '\\' => {
                    self.bump();
                }
                _ => {}
            }
        }
    }

    pub fn number(&mut self) -> String {
        let mut text = String::new();
        while let Some(c) = self.peek() {
            let exponent_sign = matches!(c, '+' | '-')
                && (text.is_empty() || text.ends_with(['e', 'E']) && !text.starts_with("0x"));
            if c.is_ascii_alphanumeric() || c == '_' || c == '.' || exponent_sign {
                text.push(c);
                self.bump();
            } else {
                break;
            }
        }
        text
    }

    /// An identifier, a raw identifier's `r#` dropped.
    pub fn ident(&mut self) -> String {
        let mut text = String::new();
        if self.peek() == Some('r') && self.peek_at(1) == Some('#') {
            self.bump();
            self.bump();
        }
        while let Some(c) = self.peek() {
            if is_ident_continue(c) {
                text.push(c);
                self.bump();
            } else {
                break;
            }
        }
        text
    }

    /// If the cursor is at `ident :`, consumes it and returns the identifier.
    pub fn field_name_ahead(&mut self) -> Option<String> {
        let c = self.peek()?;
        if !is_ident_start(c) {
            return None;
        }
        let saved = (self.pos, self.line, self.column);
        let name = self.ident();
        self.skip_trivia();
        if !name.is_empty() && self.peek() == Some(':') && self.peek_at(1) != Some(':') {
            self.bump();
            return Some(name);
        }
        (self.pos, self.line, self.column) = saved;
        None
    }
}

pub(crate) fn is_ident_start(c: char) -> bool {
    c.is_alphabetic() || c == '_'
}

fn is_ident_continue(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// Whether `c` can start a number (a sign, a digit or a leading dot).
pub(crate) fn is_number_start(c: char) -> bool {
    c.is_ascii_digit() || matches!(c, '-' | '+' | '.')
}

fn unescape(e: char) -> char {
    match e {
        'n' => '\n',
        't' => '\t',
        'r' => '\r',
        '0' => '\0',
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strings_decode_escapes_and_raw_strings_keep_quotes() {
        let mut c = Cursor::new(r###""a\"b\n" r##"x "# y"## rest"###);
        assert_eq!(c.string(), "a\"b\n");
        c.skip_trivia();
        c.bump();
        assert_eq!(c.raw_string(), "x \"# y");
        c.skip_trivia();
        assert_eq!(c.ident(), "rest");
        assert_eq!(c.peek(), None);
    }

    #[test]
    fn comments_nest_and_count_lines() {
        let mut c = Cursor::new("// one\n/* a /* b */ c */\n  x");
        c.skip_trivia();
        assert_eq!((c.line, c.column, c.peek()), (3, 3, Some('x')));
    }

    #[test]
    fn numbers_take_exponent_signs_but_not_a_following_minus() {
        let mut c = Cursor::new("-1.5e-3-2");
        assert_eq!(c.number(), "-1.5e-3");
        let mut hex = Cursor::new("0xE-1");
        assert_eq!(hex.number(), "0xE");
    }

    #[test]
    fn a_field_name_needs_a_single_colon() {
        let mut c = Cursor::new("name : 1");
        assert_eq!(c.field_name_ahead().as_deref(), Some("name"));
        let mut path = Cursor::new("a::b");
        assert_eq!(path.field_name_ahead(), None);
        assert_eq!(path.offset(), 0);
    }
}
