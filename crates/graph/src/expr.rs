//! The expression language of sizes, counts and conditions.
//!
//! Numbers, parameter names (dotted: `shadow.size`; prefixed locals: `light_3/point_light`),
//! `+ - * / %`, parentheses, comparisons, `&& || !` (booleans are 1 and 0) and the functions
//! min, max, ceil, floor, round, log2, pow, sqrt, abs. Errors carry the character offset.

use crate::names::{continues_name, continues_number, starts_name};
use std::fmt;

/// A problem inside an expression, at a character offset of its text.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ExprError {
    /// 0-based character offset into the expression text.
    pub offset: usize,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for ExprError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} (at character {})", self.message, self.offset + 1)
    }
}

/// A parsed expression.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Ast {
    node: Node,
}

#[derive(Debug, Clone, PartialEq)]
enum Node {
    Number(f64),
    Param { name: String, offset: usize },
    Unary(UnaryOp, Box<Node>),
    Binary(BinaryOp, Box<Node>, Box<Node>),
    Call { func: Func, args: Vec<Node> },
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum UnaryOp {
    Neg,
    Not,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum BinaryOp {
    Add,
    Sub,
    Mul,
    Div,
    Rem,
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
    And,
    Or,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Func {
    Min,
    Max,
    Ceil,
    Floor,
    Round,
    Log2,
    Pow,
    Sqrt,
    Abs,
}

impl Func {
    fn from_name(name: &str) -> Option<Func> {
        Some(match name {
            "min" => Func::Min,
            "max" => Func::Max,
            "ceil" => Func::Ceil,
            "floor" => Func::Floor,
            "round" => Func::Round,
            "log2" => Func::Log2,
            "pow" => Func::Pow,
            "sqrt" => Func::Sqrt,
            "abs" => Func::Abs,
            _ => return None,
        })
    }

    fn arity(self) -> usize {
        match self {
            Func::Min | Func::Max | Func::Pow => 2,
            _ => 1,
        }
    }

    fn apply(self, a: &[f64]) -> f64 {
        match self {
            Func::Min => a[0].min(a[1]),
            Func::Max => a[0].max(a[1]),
            Func::Ceil => a[0].ceil(),
            Func::Floor => a[0].floor(),
            Func::Round => a[0].round(),
            Func::Log2 => a[0].log2(),
            Func::Pow => a[0].powf(a[1]),
            Func::Sqrt => a[0].sqrt(),
            Func::Abs => a[0].abs(),
        }
    }
}

impl Ast {
    /// Parses expression text.
    pub fn parse(text: &str) -> Result<Ast, ExprError> {
        let mut p = Parser {
            chars: text.chars().collect(),
            pos: 0,
            depth: 0,
        };
        let node = p.or()?;
        p.skip_space();
        if let Some(c) = p.peek() {
            return Err(p.error(format!("unexpected `{c}` after the expression")));
        }
        Ok(Ast { node })
    }

    /// Evaluates with `lookup` giving each parameter's value (or an error for an unknown one).
    pub fn eval(
        &self,
        lookup: &mut dyn FnMut(&str, usize) -> Result<f64, ExprError>,
    ) -> Result<f64, ExprError> {
        eval(&self.node, lookup)
    }
}

/// How a condition uses a parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum SwitchUse {
    /// As a truth value: the whole condition, or an operand of `!`, `&&` or `||`.
    Switch,
    /// Compared with `==` or `!=` to a number (`method == 1`).
    Selector,
}

impl Ast {
    /// The parameters this expression, read as a condition, uses as switches or selectors,
    /// each with its character offset, in the order written.
    pub fn switch_uses(&self) -> Vec<(&str, usize, SwitchUse)> {
        let mut out = Vec::new();
        switch_uses(&self.node, true, &mut out);
        out
    }
}

/// `as_truth`: whether `node`'s value is read as true or false where it stands.
fn switch_uses<'a>(node: &'a Node, as_truth: bool, out: &mut Vec<(&'a str, usize, SwitchUse)>) {
    match node {
        Node::Number(_) => {}
        Node::Param { name, offset } => {
            if as_truth {
                out.push((name, *offset, SwitchUse::Switch));
            }
        }
        Node::Unary(op, a) => switch_uses(a, *op == UnaryOp::Not, out),
        Node::Binary(BinaryOp::Eq | BinaryOp::Ne, a, b) => {
            for (x, y) in [(a, b), (b, a)] {
                if let (Node::Param { name, offset }, Node::Number(_)) = (&**x, &**y) {
                    out.push((name, *offset, SwitchUse::Selector));
                }
            }
            switch_uses(a, false, out);
            switch_uses(b, false, out);
        }
        Node::Binary(op, a, b) => {
            let logical = matches!(op, BinaryOp::And | BinaryOp::Or);
            switch_uses(a, logical, out);
            switch_uses(b, logical, out);
        }
        Node::Call { args, .. } => {
            for a in args {
                switch_uses(a, false, out);
            }
        }
    }
}

fn truth(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

fn eval(
    node: &Node,
    lookup: &mut dyn FnMut(&str, usize) -> Result<f64, ExprError>,
) -> Result<f64, ExprError> {
    Ok(match node {
        Node::Number(v) => *v,
        Node::Param { name, offset } => lookup(name, *offset)?,
        Node::Unary(UnaryOp::Neg, a) => -eval(a, lookup)?,
        Node::Unary(UnaryOp::Not, a) => truth(eval(a, lookup)? == 0.0),
        Node::Binary(op, a, b) => {
            let (x, y) = (eval(a, lookup)?, eval(b, lookup)?);
            match op {
                BinaryOp::Add => x + y,
                BinaryOp::Sub => x - y,
                BinaryOp::Mul => x * y,
                BinaryOp::Div => x / y,
                BinaryOp::Rem => x % y,
                BinaryOp::Lt => truth(x < y),
                BinaryOp::Le => truth(x <= y),
                BinaryOp::Gt => truth(x > y),
                BinaryOp::Ge => truth(x >= y),
                BinaryOp::Eq => truth(x == y),
                BinaryOp::Ne => truth(x != y),
                BinaryOp::And => truth(x != 0.0 && y != 0.0),
                BinaryOp::Or => truth(x != 0.0 || y != 0.0),
            }
        }
        Node::Call { func, args } => {
            let values = args
                .iter()
                .map(|a| eval(a, lookup))
                .collect::<Result<Vec<_>, _>>()?;
            func.apply(&values)
        }
    })
}

/// Deepest nesting accepted; deeper text is an error rather than a stack overflow.
const MAX_DEPTH: usize = 64;

struct Parser {
    chars: Vec<char>,
    pos: usize,
    depth: usize,
}

impl Parser {
    fn peek(&self) -> Option<char> {
        self.chars.get(self.pos).copied()
    }

    fn error(&self, message: impl Into<String>) -> ExprError {
        ExprError {
            offset: self.pos,
            message: message.into(),
        }
    }

    fn skip_space(&mut self) {
        while self.peek().is_some_and(char::is_whitespace) {
            self.pos += 1;
        }
    }

    /// Consumes `op` if the text continues with it.
    fn eat(&mut self, op: &str) -> bool {
        self.skip_space();
        let n = op.chars().count();
        let ahead: String = self.chars.iter().skip(self.pos).take(n).collect();
        if ahead == op {
            self.pos += n;
            true
        } else {
            false
        }
    }

    fn or(&mut self) -> Result<Node, ExprError> {
        let mut left = self.and()?;
        while self.eat("||") {
            let right = self.and()?;
            left = Node::Binary(BinaryOp::Or, Box::new(left), Box::new(right));
        }
        Ok(left)
    }

    fn and(&mut self) -> Result<Node, ExprError> {
        let mut left = self.comparison()?;
        while self.eat("&&") {
            let right = self.comparison()?;
            left = Node::Binary(BinaryOp::And, Box::new(left), Box::new(right));
        }
        Ok(left)
    }

    fn comparison(&mut self) -> Result<Node, ExprError> {
        let left = self.sum()?;
        let ops = [
            ("<=", BinaryOp::Le),
            (">=", BinaryOp::Ge),
            ("==", BinaryOp::Eq),
            ("!=", BinaryOp::Ne),
            ("<", BinaryOp::Lt),
            (">", BinaryOp::Gt),
        ];
        for (text, op) in ops {
            if self.eat(text) {
                let right = self.sum()?;
                return Ok(Node::Binary(op, Box::new(left), Box::new(right)));
            }
        }
        Ok(left)
    }

    fn sum(&mut self) -> Result<Node, ExprError> {
        let mut left = self.product()?;
        loop {
            let op = if self.eat("+") {
                BinaryOp::Add
            } else if self.eat("-") {
                BinaryOp::Sub
            } else {
                return Ok(left);
            };
            let right = self.product()?;
            left = Node::Binary(op, Box::new(left), Box::new(right));
        }
    }

    fn product(&mut self) -> Result<Node, ExprError> {
        let mut left = self.unary()?;
        loop {
            let op = if self.eat("*") {
                BinaryOp::Mul
            } else if self.eat("/") {
                BinaryOp::Div
            } else if self.eat("%") {
                BinaryOp::Rem
            } else {
                return Ok(left);
            };
            let right = self.unary()?;
            left = Node::Binary(op, Box::new(left), Box::new(right));
        }
    }

    fn unary(&mut self) -> Result<Node, ExprError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(self.error("expression nested too deeply"));
        }
        let node = if self.eat("-") {
            Node::Unary(UnaryOp::Neg, Box::new(self.unary()?))
        } else if self.peek_is("!") && !self.peek_is("!=") && self.eat("!") {
            Node::Unary(UnaryOp::Not, Box::new(self.unary()?))
        } else if self.eat("+") {
            self.unary()?
        } else {
            self.primary()?
        };
        self.depth -= 1;
        Ok(node)
    }

    fn peek_is(&mut self, op: &str) -> bool {
        self.skip_space();
        op.chars()
            .enumerate()
            .all(|(i, c)| self.chars.get(self.pos + i) == Some(&c))
    }

    fn primary(&mut self) -> Result<Node, ExprError> {
        self.skip_space();
        let Some(c) = self.peek() else {
            return Err(self.error("expected a number, a parameter name or `(`, found the end"));
        };
        if c == '(' {
            self.pos += 1;
            let inner = self.or()?;
            if !self.eat(")") {
                return Err(self.error("expected `)`"));
            }
            return Ok(inner);
        }
        if c.is_ascii_digit() || c == '.' {
            return self.number();
        }
        if starts_name(c) {
            return self.name();
        }
        Err(self.error(format!(
            "expected a number, a parameter name or `(`, found `{c}`"
        )))
    }

    fn number(&mut self) -> Result<Node, ExprError> {
        let start = self.pos;
        let mut text = String::new();
        while let Some(c) = self.peek() {
            if continues_number(c, &text) {
                if c != '_' {
                    text.push(c);
                }
                self.pos += 1;
            } else {
                break;
            }
        }
        text.parse::<f64>()
            .map(Node::Number)
            .map_err(|_| ExprError {
                offset: start,
                message: format!("`{text}` is not a number"),
            })
    }

    fn name(&mut self) -> Result<Node, ExprError> {
        let start = self.pos;
        let mut name = String::new();
        while let Some(c) = self.peek() {
            if continues_name(c, self.chars.get(self.pos + 1).copied()) {
                name.push(c);
                self.pos += 1;
            } else {
                break;
            }
        }
        match name.as_str() {
            "true" => return Ok(Node::Number(1.0)),
            "false" => return Ok(Node::Number(0.0)),
            _ => {}
        }
        self.skip_space();
        if self.peek() != Some('(') {
            return Ok(Node::Param {
                name,
                offset: start,
            });
        }
        let Some(func) = Func::from_name(&name) else {
            return Err(ExprError {
                offset: start,
                message: format!(
                    "unknown function `{name}` (expected min, max, ceil, floor, round, log2, \
                     pow, sqrt or abs)"
                ),
            });
        };
        self.pos += 1;
        let mut args = Vec::new();
        if !self.eat(")") {
            loop {
                args.push(self.or()?);
                if self.eat(")") {
                    break;
                }
                if !self.eat(",") {
                    return Err(self.error("expected `,` or `)` in the argument list"));
                }
            }
        }
        if args.len() != func.arity() {
            return Err(ExprError {
                offset: start,
                message: format!(
                    "`{name}` takes {} argument(s), found {}",
                    func.arity(),
                    args.len()
                ),
            });
        }
        Ok(Node::Call { func, args })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval_with(text: &str, vars: &[(&str, f64)]) -> Result<f64, ExprError> {
        let ast = Ast::parse(text)?;
        ast.eval(&mut |name, offset| {
            vars.iter()
                .find(|(n, _)| *n == name)
                .map(|(_, v)| *v)
                .ok_or(ExprError {
                    offset,
                    message: format!("unknown parameter `{name}`"),
                })
        })
    }

    #[test]
    fn switch_uses_are_truth_values_and_equality_with_numbers() {
        let uses = |text: &str| -> Vec<(String, usize, SwitchUse)> {
            Ast::parse(text)
                .expect("parses")
                .switch_uses()
                .into_iter()
                .map(|(n, o, u)| (n.to_owned(), o, u))
                .collect()
        };
        use SwitchUse::{Selector, Switch};
        assert_eq!(uses("on"), [("on".to_owned(), 0, Switch)]);
        assert_eq!(
            uses("!a && (b || m == 2)"),
            [
                ("a".to_owned(), 1, Switch),
                ("b".to_owned(), 7, Switch),
                ("m".to_owned(), 12, Selector)
            ]
        );
        assert_eq!(uses("1 != mode"), [("mode".to_owned(), 5, Selector)]);
        // Sizes, comparisons of order and arithmetic are no switches.
        assert!(uses("w > 100 && l < levels").is_empty());
        assert!(uses("max(a, b) + c").is_empty());
        assert!(uses("a == b").is_empty());
    }

    #[test]
    fn arithmetic_precedence_and_functions() {
        assert_eq!(eval_with("1 + 2 * 3", &[]), Ok(7.0));
        assert_eq!(eval_with("(1 + 2) * 3 % 4", &[]), Ok(1.0));
        assert_eq!(eval_with("-2 * -3", &[]), Ok(6.0));
        assert_eq!(
            eval_with("shadow.size / 32", &[("shadow.size", 1024.0)]),
            Ok(32.0)
        );
        assert_eq!(
            eval_with("min(shadow.size / 4, 256)", &[("shadow.size", 512.0)]),
            Ok(128.0)
        );
        assert_eq!(eval_with("log2(4096) - 2", &[]), Ok(10.0));
        assert_eq!(
            eval_with("pow(2, 10) + sqrt(16) + abs(-1)", &[]),
            Ok(1029.0)
        );
        assert_eq!(
            eval_with("ceil(1.2) + floor(1.8) + round(2.5)", &[]),
            Ok(6.0)
        );
        assert_eq!(eval_with("max(1e3, 2.5E-1)", &[]), Ok(1000.0));
    }

    #[test]
    fn comparisons_and_logic_give_one_or_zero() {
        let v = [("a", 3.0), ("b", 0.0)];
        assert_eq!(eval_with("a >= 3 && !b", &v), Ok(1.0));
        assert_eq!(eval_with("a < 3 || b != 0", &v), Ok(0.0));
        assert_eq!(eval_with("a == 3", &v), Ok(1.0));
        assert_eq!(eval_with("!(a > 2)", &v), Ok(0.0));
        assert_eq!(eval_with("true + false", &v), Ok(1.0));
    }

    #[test]
    fn params_are_looked_up_with_their_offsets() {
        let ast = Ast::parse("min(shadow.size, x) + shadow.size").expect("parses");
        let mut seen = Vec::new();
        let value = ast.eval(&mut |name, offset| {
            seen.push((name.to_owned(), offset));
            Ok(2.0)
        });
        assert_eq!(value, Ok(4.0));
        let expected = [("shadow.size", 4), ("x", 17), ("shadow.size", 22)];
        let expected: Vec<(String, usize)> =
            expected.iter().map(|(n, o)| (n.to_string(), *o)).collect();
        assert_eq!(seen, expected);
    }

    #[test]
    fn errors_name_the_offset() {
        let e = Ast::parse("1 + * 2").expect_err("syntax");
        assert_eq!(e.offset, 4);
        assert_eq!(
            e.message,
            "expected a number, a parameter name or `(`, found `*`"
        );
        let e = Ast::parse("(1 + 2").expect_err("open paren");
        assert_eq!((e.offset, e.message.as_str()), (6, "expected `)`"));
        let e = Ast::parse("mix(1, 2)").expect_err("function");
        assert_eq!(e.offset, 0);
        assert!(e.message.starts_with("unknown function `mix`"));
        let e = Ast::parse("min(1)").expect_err("arity");
        assert_eq!(e.message, "`min` takes 2 argument(s), found 1");
        let e = Ast::parse("2 3").expect_err("trailing");
        assert_eq!(
            (e.offset, e.message.as_str()),
            (2, "unexpected `3` after the expression")
        );
        let e = eval_with("4 * slices", &[]).expect_err("unknown");
        assert_eq!(
            (e.offset, e.message.as_str()),
            (4, "unknown parameter `slices`")
        );
        let e = Ast::parse("").expect_err("empty");
        assert_eq!(e.offset, 0);
        let deep = format!("{}1{}", "(".repeat(200), ")".repeat(200));
        assert_eq!(
            Ast::parse(&deep).expect_err("deep").message,
            "expression nested too deeply"
        );
    }
}
