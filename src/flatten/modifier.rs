//! Modifiers as a tree, and their merging (outer overrides inner, spec §7.2).

use std::rc::Rc;

use indexmap::IndexMap;

use crate::ast;
use crate::diagnostics::{Code, Diagnostic, Span};
use crate::library::ClassId;

use super::InstanceId;

/// Where a modifier's expression must be evaluated: the instance whose class wrote it
/// (None: only lexical scope, e.g. a type definition) and the class for name lookup.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scope {
    pub instance: Option<InstanceId>,
    pub class: ClassId,
}

/// A binding expression with its scope. `index` selects one element of an array value
/// (used when a modifier without `each` is split over an array of components).
#[derive(Debug, Clone, PartialEq)]
pub struct Binding {
    pub expr: ast::Expr,
    pub scope: Scope,
    pub index: Vec<usize>,
}

/// A merged modification: an optional binding and nested modifiers by element name.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mod {
    pub binding: Option<Binding>,
    pub children: IndexMap<String, Mod>,
    pub each: bool,
    pub final_: bool,
    /// Where it was written (for "unknown modifier" errors).
    pub span: Option<Span>,
    /// `redeclare ...`: the element that replaces the one this modifier is for.
    pub redeclare: Option<Rc<Redeclared>>,
}

/// A redeclared element with the scope its text was written in (where its type name and
/// its modifiers' expressions are looked up).
#[derive(Debug, Clone, PartialEq)]
pub enum Redeclared {
    /// `redeclare Sine signal(f = 2)`: a component of a new type. Its own modification is
    /// already part of the carrying [`Mod`].
    Component {
        comp: Rc<ast::Component>,
        scope: Scope,
    },
    /// `redeclare package Medium = Water`, `redeclare type T = Real`: a replaceable class.
    Class {
        def: Rc<ast::ClassDef>,
        scope: Scope,
    },
}

impl Mod {
    pub fn is_empty(&self) -> bool {
        self.binding.is_none() && self.children.is_empty() && self.redeclare.is_none()
    }

    /// Build from the AST form `(args) = binding`, evaluated in `scope`.
    pub fn from_ast(m: &ast::Modification, scope: Scope) -> Result<Mod, Diagnostic> {
        let mut out = match &m.arguments {
            Some(args) => Mod::from_args(args, scope)?,
            None => Mod::default(),
        };
        out.binding = m.binding.as_ref().map(|e| Binding {
            expr: e.clone(),
            scope,
            index: vec![],
        });
        out.span = Some(m.span);
        Ok(out)
    }

    /// Build from a class-modification argument list `(a = 1, b(c = 2))`.
    pub fn from_args(args: &[ast::Argument], scope: Scope) -> Result<Mod, Diagnostic> {
        let mut out = Mod::default();
        for arg in args {
            match arg {
                ast::Argument::Modify {
                    each,
                    final_,
                    name,
                    modification,
                    span,
                    ..
                } => {
                    let mut m = match modification {
                        Some(m) => Mod::from_ast(m, scope)?,
                        None => Mod::default(),
                    };
                    m.each = *each;
                    m.final_ = *final_;
                    m.span = Some(*span);
                    // `a.b = 1` is `a(b = 1)`.
                    for part in name.parts.iter().skip(1).rev() {
                        let mut outer = Mod {
                            span: Some(*span),
                            ..Mod::default()
                        };
                        outer.children.insert(part.name.clone(), m);
                        m = outer;
                    }
                    let first = name
                        .parts
                        .first()
                        .map(|p| p.name.clone())
                        .unwrap_or_default();
                    let merged = match out.children.shift_remove(&first) {
                        Some(prev) => merge_same_level(prev, m, &first)?,
                        None => m,
                    };
                    out.children.insert(first, merged);
                }
                ast::Argument::Redeclare {
                    each,
                    final_,
                    element,
                    span,
                } => {
                    let (name, mut m) = match element.as_ref() {
                        ast::Element::Component(c) => {
                            let mut m = match &c.modification {
                                Some(md) => Mod::from_ast(md, scope)?,
                                None => Mod::default(),
                            };
                            m.redeclare = Some(Rc::new(Redeclared::Component {
                                comp: Rc::new(c.clone()),
                                scope,
                            }));
                            (c.name.name.clone(), m)
                        }
                        ast::Element::Class(def) => {
                            let m = Mod {
                                redeclare: Some(Rc::new(Redeclared::Class {
                                    def: Rc::new(def.as_ref().clone()),
                                    scope,
                                })),
                                ..Mod::default()
                            };
                            (def.name.name.clone(), m)
                        }
                        _ => continue,
                    };
                    m.each = *each;
                    m.final_ = *final_;
                    m.span = Some(*span);
                    if let Some(prev) = out.children.get(&name) {
                        let mut d = Diagnostic::new(
                            Code::DuplicateModifier,
                            format!("`{name}` is modified twice"),
                        )
                        .at(*span);
                        if let Some(s) = prev.span {
                            d = d.also(s, "first modified here");
                        }
                        return Err(d.with_help("keep one of the two modifiers"));
                    }
                    out.children.insert(name, m);
                }
            }
        }
        Ok(out)
    }
}

/// Two modifiers of the same element in one argument list: allowed only when they touch
/// different attributes (`x(start = 1), x(fixed = true)`).
fn merge_same_level(a: Mod, b: Mod, name: &str) -> Result<Mod, Diagnostic> {
    if a.binding.is_some() && b.binding.is_some() {
        let mut d = Diagnostic::new(
            Code::DuplicateModifier,
            format!("`{name}` is modified twice"),
        );
        if let Some(s) = b.span {
            d = d.at(s);
        }
        if let Some(s) = a.span {
            d = d.also(s, "first modified here");
        }
        return Err(d.with_help("keep one of the two modifiers"));
    }
    let mut out = a;
    if b.binding.is_some() {
        out.binding = b.binding;
    }
    for (k, v) in b.children {
        let merged = match out.children.shift_remove(&k) {
            Some(prev) => merge_same_level(prev, v, &k)?,
            None => v,
        };
        out.children.insert(k, merged);
    }
    out.each |= b.each;
    out.final_ |= b.final_;
    Ok(out)
}

/// Merge an outer modifier over an inner one: the outer binding wins, children merge
/// recursively. Modifying a `final` element is an error.
pub fn merge(outer: &Mod, inner: &Mod, name: &str) -> Result<Mod, Diagnostic> {
    if inner.final_ && !outer.is_empty() {
        let mut d = Diagnostic::new(
            Code::DuplicateModifier,
            format!("`{name}` is final and cannot be modified"),
        );
        if let Some(s) = outer.span {
            d = d.at(s);
        }
        if let Some(s) = inner.span {
            d = d.also(s, "declared final here");
        }
        return Err(d.with_help("remove this modifier"));
    }
    let mut out = inner.clone();
    if outer.redeclare.is_some() {
        out.redeclare.clone_from(&outer.redeclare);
    }
    if outer.binding.is_some() {
        out.binding = outer.binding.clone();
        out.each = outer.each;
    }
    for (k, v) in &outer.children {
        let merged = match inner.children.get(k) {
            Some(i) => merge(v, i, k)?,
            None => v.clone(),
        };
        out.children.insert(k.clone(), merged);
    }
    if outer.span.is_some() {
        out.span = outer.span;
    }
    out.final_ |= outer.final_;
    Ok(out)
}

/// The part of a modifier that applies to one element of an array of components:
/// bindings without `each` select the element's entry of the array value.
pub fn element_of(m: &Mod, index: &[usize]) -> Mod {
    let mut out = m.clone();
    if let Some(b) = &mut out.binding {
        if !m.each {
            b.index.extend_from_slice(index);
        }
    }
    for (_, c) in out.children.iter_mut() {
        *c = element_of(c, index);
    }
    out
}
