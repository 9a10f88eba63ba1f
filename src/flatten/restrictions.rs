//! Restrictions of the specialized classes (spec 4.7) and of inheritance between them
//! (spec 7.1.3, 4.5.2, 14.2): checked on the class text as it is collected, so they hold
//! for every instance and for every class a model inherits from.

use crate::ast::{self, Causality, ClassBody, ClassDef, ClassKind, Element, Section, Variability};
use crate::diagnostics::{Code, Diagnostic, Span};

/// The kinds of class that a class of kind `derived` may extend (spec 7.1.3), besides
/// `class`, which any kind may extend (and which may extend any kind).
fn allowed_bases(derived: ClassKind) -> &'static [ClassKind] {
    use ClassKind::*;
    match derived {
        Package => &[Package],
        Operator => &[Operator],
        Function => &[Function],
        OperatorFunction => &[Function, OperatorFunction],
        Type => &[Type],
        Record => &[Record],
        OperatorRecord => &[OperatorRecord],
        ExpandableConnector => &[ExpandableConnector],
        Connector => &[Type, Record, OperatorRecord, Connector],
        Block => &[Record, Block],
        Model => &[Record, Block, Model],
        Class => &[],
    }
}

fn kind_allowed(derived: ClassKind, base: ClassKind) -> bool {
    derived == ClassKind::Class
        || base == ClassKind::Class
        || allowed_bases(derived).contains(&base)
}

fn plural(kind: ClassKind) -> String {
    match kind {
        ClassKind::Class => "classes".to_string(),
        k => format!("{}s", k.keyword()),
    }
}

/// `def` (a class of the library) extends `base` (found by the name at `at`): the base's
/// kind must be one the derived kind may inherit from; an operator record can only be
/// extended by a short class definition, and no class may extend a class enclosing one;
/// a short class with array dimensions or `input`/`output` can only be extended alone.
pub(crate) fn check_extends(
    def: &ClassDef,
    base: &ClassDef,
    base_name: &str,
    at: Span,
) -> Result<(), Diagnostic> {
    if !kind_allowed(def.kind, base.kind) {
        let allowed = allowed_bases(def.kind)
            .iter()
            .map(|k| plural(*k))
            .chain(std::iter::once("classes".to_string()))
            .collect::<Vec<_>>()
            .join(", ");
        return Err(Diagnostic::new(
            Code::InvalidUse,
            format!(
                "the {} `{}` cannot extend the {} `{base_name}`",
                def.kind.keyword(),
                def.name.name,
                base.kind.keyword()
            ),
        )
        .at(at)
        .also(base.name.span, format!("`{base_name}` is declared a {} here", base.kind.keyword()))
        .with_help(format!(
            "a {} may only extend {allowed} (spec 7.1.3); change the kind of one of the two classes, or use a component instead of inheritance",
            def.kind.keyword()
        )));
    }
    if base.kind == ClassKind::OperatorRecord && matches!(def.body, ClassBody::Long(_)) {
        return Err(Diagnostic::new(
            Code::InvalidUse,
            format!("the operator record `{base_name}` cannot be extended"),
        )
        .at(at)
        .with_help(format!(
            "only a short class definition may specialise an operator record (`operator record {} = {base_name}(...)`, spec 14.2); declare a component of it instead",
            def.name.name
        )));
    }
    if let Some(inner) = enclosed_operator_record(base) {
        return Err(Diagnostic::new(
            Code::InvalidUse,
            format!(
                "`{base_name}` encloses the operator record `{}` and cannot be extended",
                inner.name.name
            ),
        )
        .at(at)
        .also(inner.name.span, "the operator record")
        .with_help(
            "refer to its classes by name (or import them) instead of extending it (spec 14.2)",
        ));
    }
    if let ClassBody::Short(s) = &base.body {
        let prefixed = s.causality != Causality::None || !s.base.dims.is_empty();
        let others = def
            .elements()
            .filter(|(_, e)| matches!(e, Element::Component(_) | Element::Extends(_)))
            .count();
        if prefixed && others > 1 {
            let what = if s.base.dims.is_empty() {
                "an `input`/`output` prefix"
            } else {
                "array dimensions"
            };
            return Err(Diagnostic::new(
                Code::InvalidUse,
                format!(
                    "`{base_name}` is defined with {what}, so `{}` may not declare or inherit other elements besides it",
                    def.name.name
                ),
            )
            .at(at)
            .also(base.name.span, format!("`{base_name}` is defined here"))
            .with_help("extend the class it is defined from instead, or declare a component of it (spec 4.5.2)"));
        }
    }
    Ok(())
}

/// An operator record defined (at any depth) inside `def`, not `def` itself.
fn enclosed_operator_record(def: &ClassDef) -> Option<&ClassDef> {
    for c in def.nested_classes() {
        if c.kind == ClassKind::OperatorRecord {
            return Some(c);
        }
        if let Some(r) = enclosed_operator_record(c) {
            return Some(r);
        }
    }
    None
}

/// The restrictions of a class's own text by its kind (spec 4.7): records and connectors
/// have no equations, algorithms or protected elements, and their elements no prefixes
/// that only make sense in models; packages hold classes and constants only.
pub(crate) fn check_class(def: &ClassDef) -> Result<(), Diagnostic> {
    check_reserved_name(&def.name, "class")?;
    let ClassBody::Long(l) = &def.body else {
        return Ok(());
    };
    let kind = def.kind;
    if matches!(kind, ClassKind::Function | ClassKind::OperatorFunction) {
        return check_function(def, &l.sections);
    }
    let what = match kind {
        ClassKind::Record | ClassKind::OperatorRecord => "a record",
        ClassKind::Connector | ClassKind::ExpandableConnector => "a connector",
        ClassKind::Package => "a package",
        _ => return Ok(()),
    };
    let name = &def.name.name;
    for s in &l.sections {
        match s {
            Section::Equations { initial, span, .. } | Section::Algorithm { initial, span, .. }
                if kind != ClassKind::Package =>
            {
                let section = match (s, initial) {
                    (Section::Equations { .. }, false) => "an equation section",
                    (Section::Equations { .. }, true) => "an initial equation section",
                    (_, false) => "an algorithm section",
                    (_, true) => "an initial algorithm section",
                };
                return Err(Diagnostic::new(
                    Code::InvalidUse,
                    format!("{what} cannot have {section}, but `{name}` has one"),
                )
                .at(*span)
                .with_help(format!(
                    "move the equations into a model that uses `{name}`, or declare `{name}` as a model (spec 4.7)"
                )));
            }
            Section::Elements {
                protected: true,
                elements,
            } if kind != ClassKind::Package => {
                if let Some(e) = elements.iter().find(|e| !matches!(e, Element::Import(_))) {
                    return Err(Diagnostic::new(
                        Code::InvalidUse,
                        format!("{what} cannot have protected elements, but `{name}` has"),
                    )
                    .at(element_span(e))
                    .with_help("make the element public, or move it out of the class (spec 4.7)"));
                }
            }
            Section::Elements { elements, .. } => {
                for e in elements {
                    let Element::Component(c) = e else { continue };
                    check_component(kind, what, name, c)?;
                }
            }
            _ => {}
        }
    }
    Ok(())
}

fn check_component(
    kind: ClassKind,
    what: &str,
    class: &str,
    c: &ast::Component,
) -> Result<(), Diagnostic> {
    let tp = &c.type_prefixes;
    let p = &c.prefixes;
    let bad = match kind {
        ClassKind::Package => {
            if tp.variability != Variability::Constant {
                let has = match tp.variability {
                    Variability::Continuous => "a variable".to_string(),
                    v => format!("a {}", v.keyword()),
                };
                return Err(Diagnostic::new(
                    Code::InvalidUse,
                    format!(
                        "a package may only contain classes and constants, but `{}` in `{class}` is {has}",
                        c.name.name
                    ),
                )
                .at(c.name.span)
                .with_help(format!(
                    "declare it `constant {} {}`, or move it into a model (spec 4.7)",
                    c.type_spec.name.dotted(),
                    c.name.name
                )));
            }
            None
        }
        ClassKind::Record | ClassKind::OperatorRecord => {
            if p.inner {
                Some("inner")
            } else if p.outer {
                Some("outer")
            } else if tp.flow {
                Some("flow")
            } else if tp.stream {
                Some("stream")
            } else if tp.causality == Causality::Input {
                Some("input")
            } else if tp.causality == Causality::Output {
                Some("output")
            } else {
                None
            }
        }
        _ => {
            if p.inner {
                Some("inner")
            } else if p.outer {
                Some("outer")
            } else {
                None
            }
        }
    };
    match bad {
        Some(prefix) => Err(Diagnostic::new(
            Code::InvalidUse,
            format!(
                "an element of {what} cannot be `{prefix}`, but `{}` in `{class}` is",
                c.name.name
            ),
        )
        .at(c.span)
        .with_help(format!(
            "remove `{prefix}` from the declaration (spec 4.7); put the prefix on the component of `{class}` instead where Modelica allows it"
        ))),
        None => Ok(()),
    }
}

fn element_span(e: &Element) -> Span {
    match e {
        Element::Extends(x) => x.span,
        Element::Import(i) => i.span,
        Element::Class(c) => c.name.span,
        Element::Component(c) => c.name.span,
    }
}

impl super::Flattener<'_> {
    /// A public connector component of a block must give every connector variable a
    /// direction (spec 4.7): `input`/`output` on the variable or on an enclosing part.
    pub(crate) fn check_block_connector(
        &mut self,
        block: super::InstanceId,
        name: &str,
        node: &super::Node,
        at: Span,
    ) -> Result<(), Diagnostic> {
        let leaves = self.leaves(node, String::new())?;
        for (rel, v) in leaves {
            if self.model.variables[v].causality != Causality::None {
                continue;
            }
            let mut up = Some(self.meta[v].owner);
            let mut directed = false;
            while let Some(i) = up {
                if i == block {
                    break;
                }
                if self.instances[i].causality != Causality::None {
                    directed = true;
                    break;
                }
                up = self.instances[i].parent;
            }
            if directed {
                continue;
            }
            let var = if rel.is_empty() {
                name.to_string()
            } else {
                format!("{name}.{rel}")
            };
            let block_name = self.instances[block].path.clone();
            let owner = if block_name.is_empty() {
                "this block".to_string()
            } else {
                format!("block `{block_name}`")
            };
            return Err(Diagnostic::new(
                Code::InvalidUse,
                format!(
                    "`{var}` in the connector `{name}` of {owner} is neither input nor output"
                ),
            )
            .at(at)
            .also(self.model.variables[v].span, "declared here without a direction")
            .with_help(format!(
                "a block's public connectors must have `input` or `output` on every variable (spec 4.7): declare `input`/`output` on `{name}` or its variables, make the connector protected, or make the class a model"
            )));
        }
        Ok(())
    }
}

/// The names of the predefined types, which no class or component may take (spec 4.8).
const RESERVED: &[&str] = &["Real", "Integer", "Boolean", "String"];

/// A class or component named like a predefined type (spec 4.8).
pub(crate) fn check_reserved_name(name: &ast::Ident, what: &str) -> Result<(), Diagnostic> {
    if RESERVED.contains(&name.name.as_str()) {
        return Err(Diagnostic::new(
            Code::InvalidUse,
            format!(
                "`{}` is a predefined type and cannot be the name of a {what}",
                name.name
            ),
        )
        .at(name.span)
        .with_help("the names Real, Integer, Boolean and String are reserved (spec 4.8); choose another name"));
    }
    Ok(())
}

/// The literals of an enumeration: distinct, and none named like an attribute of the
/// type (spec 4.9.5).
pub(crate) fn check_enumeration(e: &ast::Enumeration) -> Result<(), Diagnostic> {
    for (i, (lit, _)) in e.literals.iter().enumerate() {
        if let Some((first, _)) = e.literals[..i].iter().find(|(l, _)| l.name == lit.name) {
            return Err(Diagnostic::new(
                Code::Duplicate,
                format!("the enumeration literal `{}` is declared twice", lit.name),
            )
            .at(lit.span)
            .also(first.span, "first declared here")
            .with_help("give each literal of an enumeration its own name"));
        }
        if ["quantity", "min", "max", "start", "fixed"].contains(&lit.name.as_str()) {
            return Err(Diagnostic::new(
                Code::InvalidUse,
                format!(
                    "`{}` is an attribute of enumeration types and cannot be a literal",
                    lit.name
                ),
            )
            .at(lit.span)
            .with_help("the names quantity, min, max, start and fixed are reserved in an enumeration (spec 4.9.5); rename the literal"));
        }
    }
    Ok(())
}

impl super::Flattener<'_> {
    /// The prefixes of a component must suit its type (spec 4.4.2.2) and its class must
    /// not be partial (spec 4.7).
    pub(crate) fn check_component_type(
        &mut self,
        comp: &ast::Component,
        ty: &super::TypeInfo,
    ) -> Result<(), Diagnostic> {
        let tp = &comp.type_prefixes;
        let type_name = comp.type_spec.name.dotted();
        match ty.base {
            super::TypeBase::Scalar(st) => {
                if tp.flow && st != crate::flat::ScalarType::Real {
                    return Err(Diagnostic::new(
                        Code::InvalidUse,
                        format!("`flow` needs a Real variable, but `{}` is of type `{type_name}`", comp.name.name),
                    )
                    .at(comp.span)
                    .with_help("declare the flow variable as a Real (or a type derived from Real), or drop `flow` (spec 4.4.2.2)"));
                }
            }
            super::TypeBase::Class(c, kind) => {
                let def = self.lib.get(c).def.clone();
                if def.partial {
                    return Err(Diagnostic::new(
                        Code::InvalidUse,
                        format!("`{type_name}` is partial and cannot be instantiated as `{}`", comp.name.name),
                    )
                    .at(comp.type_spec.span)
                    .also(def.name.span, "declared partial here")
                    .with_help("use a class that extends it and completes it, or redeclare the component with one (spec 4.7)"));
                }
                let causality = if tp.causality != Causality::None {
                    tp.causality
                } else {
                    ty.causality
                };
                if matches!(kind, ClassKind::Model | ClassKind::Block) {
                    let prefix = if tp.flow {
                        Some("flow")
                    } else if tp.stream {
                        Some("stream")
                    } else if causality == Causality::Input {
                        Some("input")
                    } else if causality == Causality::Output {
                        Some("output")
                    } else if tp.variability != Variability::Continuous {
                        Some(tp.variability.keyword())
                    } else {
                        None
                    };
                    if let Some(prefix) = prefix {
                        return Err(Diagnostic::new(
                            Code::InvalidUse,
                            format!(
                                "`{prefix}` cannot be applied to `{}`, a component of the {} `{type_name}`",
                                comp.name.name,
                                kind.keyword()
                            ),
                        )
                        .at(comp.span)
                        .with_help(format!("drop `{prefix}`: it applies to variables, records and connectors, not to {}s (spec 4.4.2.2)", kind.keyword())));
                    }
                    return Ok(());
                }
                let (flows, directed) = self.element_prefixes(c, 0);
                if tp.flow {
                    if let Some(at) = flows {
                        return Err(Diagnostic::new(
                            Code::InvalidUse,
                            format!("`{}` is declared `flow`, but `{type_name}` already has flow or stream elements", comp.name.name),
                        )
                        .at(comp.span)
                        .also(at, "declared here")
                        .with_help("drop `flow` from the component, or from the elements (spec 4.4.2.2)"));
                    }
                }
                if causality != Causality::None {
                    if let Some(at) = directed {
                        let prefix = if causality == Causality::Input {
                            "input"
                        } else {
                            "output"
                        };
                        return Err(Diagnostic::new(
                            Code::InvalidUse,
                            format!("`{}` is `{prefix}`, but `{type_name}` has elements that are already input or output", comp.name.name),
                        )
                        .at(comp.span)
                        .also(at, "declared here")
                        .with_help(format!("drop `{prefix}` from the component, or the input/output prefixes from the elements (spec 4.4.2.2)")));
                    }
                }
            }
        }
        Ok(())
    }

    /// The first element of class `c` (own or inherited) declared flow/stream, and the
    /// first declared input/output.
    fn element_prefixes(
        &mut self,
        c: crate::library::ClassId,
        depth: usize,
    ) -> (Option<Span>, Option<Span>) {
        let mut flows = None;
        let mut directed = None;
        if depth > 16 {
            return (flows, directed);
        }
        let def = self.lib.get(c).def.clone();
        for (_, e) in def.elements() {
            if let Element::Component(x) = e {
                if flows.is_none() && (x.type_prefixes.flow || x.type_prefixes.stream) {
                    flows = Some(x.span);
                }
                if directed.is_none() && x.type_prefixes.causality != Causality::None {
                    directed = Some(x.span);
                }
            }
        }
        for b in self.lib.extends_bases(c, 0).iter() {
            let (f, d) = self.element_prefixes(*b, depth + 1);
            flows = flows.or(f);
            directed = directed.or(d);
        }
        (flows, directed)
    }
}

/// A class that `def` inherits from `base` and one `def` declares itself under the same
/// name must be the same class (spec 7.1: inherited elements of one name are identical).
pub(crate) fn check_inherited_classes(
    def: &ClassDef,
    base: &ClassDef,
    base_name: &str,
    sources: &crate::diagnostics::SourceMap,
) -> Result<(), Diagnostic> {
    // Two declarations are the same class when their text is (up to white space).
    let text = |c: &ClassDef| -> String {
        sources
            .snippet(c.span)
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
    };
    for inherited in base.nested_classes() {
        let clash = def.nested_classes().find(|own| {
            own.name.name == inherited.name.name
                && !own.prefixes.redeclare
                && own.span != inherited.span
                && text(own) != text(inherited)
        });
        if let Some(own) = clash {
            return Err(Diagnostic::new(
                Code::Duplicate,
                format!(
                    "`{}` is declared here and also inherited from `{base_name}` as a different class",
                    own.name.name
                ),
            )
            .at(own.name.span)
            .also(inherited.name.span, "the inherited class")
            .with_help("rename one of them, or redeclare the inherited class (`redeclare model ...`) if it is replaceable (spec 7.1)"));
        }
    }
    Ok(())
}

/// A function (spec 12.2): public components are inputs or outputs, at most one
/// algorithm section, no equations or initial algorithms, and inputs are never assigned.
fn check_function(def: &ClassDef, sections: &[Section]) -> Result<(), Diagnostic> {
    let name = &def.name.name;
    let mut algorithms = 0;
    let mut inputs: Vec<&str> = Vec::new();
    for s in sections {
        match s {
            Section::Equations { span, .. } => {
                return Err(Diagnostic::new(
                    Code::InvalidUse,
                    format!(
                        "a function cannot have equations, but `{name}` has an equation section"
                    ),
                )
                .at(*span)
                .with_help(
                    "write the body as an algorithm section with assignments `:=` (spec 12.2)",
                ));
            }
            Section::Algorithm {
                initial: true,
                span,
                ..
            } => {
                return Err(Diagnostic::new(
                    Code::InvalidUse,
                    format!("a function cannot have an initial algorithm, but `{name}` has one"),
                )
                .at(*span)
                .with_help(
                    "move the statements into the function's algorithm section (spec 12.2)",
                ));
            }
            Section::Algorithm { span, .. } => {
                algorithms += 1;
                if algorithms > 1 {
                    return Err(Diagnostic::new(
                        Code::InvalidUse,
                        format!(
                            "a function has at most one algorithm section, but `{name}` has more"
                        ),
                    )
                    .at(*span)
                    .with_help("join the statements into one algorithm section (spec 12.2)"));
                }
            }
            Section::Elements {
                protected,
                elements,
            } => {
                for e in elements {
                    let Element::Component(c) = e else { continue };
                    match c.type_prefixes.causality {
                        Causality::Input => inputs.push(c.name.name.as_str()),
                        Causality::Output => {}
                        Causality::None if !*protected => {
                            return Err(Diagnostic::new(
                                Code::InvalidUse,
                                format!(
                                    "`{}` is a public element of the function `{name}` but neither input nor output",
                                    c.name.name
                                ),
                            )
                            .at(c.name.span)
                            .with_help("declare it `input` or `output`, or move it to a protected section as a local variable (spec 12.2)"));
                        }
                        Causality::None => {}
                    }
                }
            }
            Section::External(_) => {}
        }
    }
    for s in sections {
        if let Section::Algorithm { statements, .. } = s {
            assigned_input(statements, &inputs)?;
        }
    }
    Ok(())
}

fn assigned_input(statements: &[ast::Statement], inputs: &[&str]) -> Result<(), Diagnostic> {
    use ast::StatementKind as K;
    for st in statements {
        match &st.kind {
            K::Assign { target, .. } => {
                let targets: Vec<&ast::Expr> = match &target.kind {
                    ast::ExprKind::Tuple(items) => items.iter().flatten().collect(),
                    _ => vec![target],
                };
                for t in targets {
                    if let ast::ExprKind::Ref(r) = &t.kind {
                        if let Some(first) = r.parts.first() {
                            if !r.global && inputs.contains(&first.ident.name.as_str()) {
                                return Err(Diagnostic::new(
                                    Code::InvalidUse,
                                    format!("`{}` is an input of the function and cannot be assigned", first.ident.name),
                                )
                                .at(t.span)
                                .with_help("assign a protected local variable initialised from the input instead (spec 12.2)"));
                            }
                        }
                    }
                }
            }
            K::If {
                branches,
                otherwise,
            } => {
                for (_, b) in branches {
                    assigned_input(b, inputs)?;
                }
                assigned_input(otherwise, inputs)?;
            }
            K::When { branches } => {
                for (_, b) in branches {
                    assigned_input(b, inputs)?;
                }
            }
            K::For { body, .. } | K::While { body, .. } => assigned_input(body, inputs)?,
            _ => {}
        }
    }
    Ok(())
}
