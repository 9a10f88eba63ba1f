//! Flattening: instantiate a model's component hierarchy into a [`FlatModel`].
//!
//! Instances are created lazily: a class's elements (its own and inherited ones, with
//! modifiers merged outer-over-inner) are collected as pending slots, and each slot is
//! instantiated when first needed — by the instance walk or by a reference from an
//! expression (a parameter used in an array size, say). Declaration order therefore does
//! not matter, and only cycles that really are cycles are errors. Package constants are
//! instantiated the same way in hidden package instances and inlined as values.

mod balance;
pub mod blame;
mod bounds;
mod call;
mod connect;
mod equations;
mod expr;
mod function;
mod implicit_range;
mod modifier;
mod restrictions;
mod unconnected;
mod variability;

use std::collections::HashMap;
use std::rc::Rc;
use std::sync::Arc;

use indexmap::IndexMap;

use crate::ast::{self, Causality, ClassBody, ClassKind, Element, Variability};
use crate::diagnostics::{Code, Diagnostic, Span};
use crate::eval::{self, EvalError};
use crate::flat::{self, Expr, FlatModel, ScalarType, Value, VarId};
use crate::library::{ClassId, Found, Library};

pub use balance::{check_balance, matching_in_order, maximum_matching, Balance};
pub use bounds::{check_parameter_bounds, format_number, Bounds, Side, PARAMETER_TOLERANCE};
pub use modifier::{Binding, Mod, Redeclared, Scope};

pub(crate) type InstanceId = usize;

/// A `--param NAME=VALUE` override, applied as the outermost modifier.
#[derive(Debug, Clone)]
pub struct Override {
    /// Dotted name relative to the model: `gear.c`.
    pub name: String,
    pub value: ast::Expr,
}

/// What a component slot of an instance holds.
#[derive(Debug, Clone)]
pub(crate) enum Node {
    Var(VarId),
    Inst(InstanceId),
    /// Elements shared: slots hand out clones of their node at every reference, and an
    /// array of 10⁴ components must not be copied each time.
    Array(Vec<usize>, std::rc::Rc<Vec<Node>>),
}

#[derive(Debug, Clone)]
pub(crate) struct Decl {
    pub comp: Rc<ast::Component>,
    /// The class whose text declares the component (scope of its type name).
    pub class: ClassId,
    pub modifier: Mod,
    pub protected: bool,
    /// The instance whose replaced classes the type name sees (a redeclaration written
    /// in an enclosing instance's modifier); `None`: the instance that holds the slot.
    pub env: Option<InstanceId>,
}

#[derive(Debug, Clone)]
pub(crate) enum Slot {
    Pending(Rc<Decl>),
    Busy(Span),
    Done(Node),
    /// A conditional component whose condition is false.
    Disabled,
    /// Its instantiation failed (already reported).
    Failed,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum InstKind {
    Model,
    Connector,
    Record,
    Package,
    Function,
}

/// Equation and algorithm sections of a class, with the class that wrote them.
#[derive(Debug, Clone)]
pub(crate) struct Sections {
    pub def: Rc<ast::ClassDef>,
    pub class: ClassId,
}

#[derive(Debug)]
pub(crate) struct Instance {
    /// Dotted path: "" for the model itself, `a.b[2]` below it.
    pub path: String,
    pub parent: Option<InstanceId>,
    pub kind: InstKind,
    pub slots: IndexMap<String, Slot>,
    pub sections: Vec<Sections>,
    /// Declared `input` / `output` (for connectors and blocks).
    pub causality: Causality,
    /// Variability imposed from outside (`parameter Rec r`).
    pub variability: Variability,
    pub flow: bool,
    /// The component declaration it instantiates (the name), for messages.
    pub decl: Span,
    /// Its replaceable classes as redeclared (`redeclare package Medium = Water`): the
    /// class each name stands for inside this instance.
    pub classes: HashMap<String, ClassId>,
    /// Names of its `inner` elements already instantiated (their slots no longer hold the
    /// declaration).
    pub inners: std::collections::HashSet<String>,
    /// The kind of the class it instantiates (`block`, `model`, ...), once filled.
    pub class_kind: Option<ClassKind>,
    /// Names of its protected elements (spec 4.1: not accessible by dot notation).
    pub protected: std::collections::HashSet<String>,
}

/// Per-variable facts the flattener needs beyond [`flat::Variable`].
#[derive(Debug, Clone)]
pub(crate) struct VarMeta {
    pub owner: InstanceId,
    /// Lives in a package or function instance: not part of the model's variables.
    pub hidden: bool,
    /// The variable belongs to a connector instance (or is a connector itself).
    pub in_connector: bool,
    /// A modifier or declaration gave it a binding equation (`t(tau = 1)`).
    pub bound: bool,
}

/// A resolved component type.
#[derive(Debug, Clone)]
pub(crate) struct TypeInfo {
    pub base: TypeBase,
    /// Modifiers of the short-class chain (outermost applied last).
    pub modifier: Mod,
    pub dims: Vec<usize>,
    pub causality: Causality,
    pub variability: Variability,
    pub flow: bool,
    pub connector: bool,
    /// The literals of an enumeration type (its values are the Integers 1..n).
    pub enumeration: Option<Arc<[String]>>,
}

#[derive(Debug, Clone, Copy)]
pub(crate) enum TypeBase {
    Scalar(ScalarType),
    Class(ClassId, ClassKind),
}

pub(crate) struct Flattener<'a> {
    pub lib: &'a mut Library,
    pub model: FlatModel,
    pub meta: Vec<VarMeta>,
    pub instances: Vec<Instance>,
    pub errors: Vec<Diagnostic>,
    /// Parameters being evaluated (cycle detection).
    evaluating: Vec<VarId>,
    packages: HashMap<ClassId, InstanceId>,
    pub connects: Vec<connect::ConnectStmt>,
    pub functions: function::Functions,
    /// Sizes of function inputs declared `[:]`, from the call's arguments.
    pub argument_sizes: HashMap<(InstanceId, String), Vec<usize>>,
    /// The function interpreter for values needed while flattening, with the generation
    /// (`functions_prepared`) it was built at.
    interpreter: Option<(usize, Rc<crate::solve::functions::Interpreter>)>,
    /// Functions whose preparation has finished (the interpreter's generation).
    pub functions_prepared: usize,
    depth: usize,
    /// Variables of components whose instantiation failed (no follow-on E211).
    failed_vars: std::collections::HashSet<VarId>,
    /// Translating an `initial algorithm`: parameters with `fixed = false` may be
    /// assigned there (they are unknowns of the initial system, spec §8.6).
    pub(crate) in_initial_algorithm: bool,
    /// Connectors (and input variables) of component instances, in declaration order.
    pub connector_decls: Vec<unconnected::ConnectorDecl>,
    /// Variables connected as part of an inside connector (filled by the connections).
    pub connected_inside: std::collections::HashSet<VarId>,
}

/// Depth of nested component instantiation beyond which a model is taken as recursive.
const MAX_DEPTH: usize = 200;

/// Flatten class `model` of `lib` with `overrides` applied.
pub fn flatten(
    lib: &mut Library,
    model: ClassId,
    overrides: &[Override],
) -> Result<FlatModel, Vec<Diagnostic>> {
    let mut f = Flattener {
        lib,
        model: FlatModel::default(),
        meta: Vec::new(),
        instances: Vec::new(),
        errors: Vec::new(),
        evaluating: Vec::new(),
        packages: HashMap::new(),
        connects: Vec::new(),
        functions: Default::default(),
        argument_sizes: HashMap::new(),
        interpreter: None,
        functions_prepared: 0,
        depth: 0,
        failed_vars: Default::default(),
        in_initial_algorithm: false,
        connector_decls: Vec::new(),
        connected_inside: Default::default(),
    };
    f.run(model, overrides);
    if !f.errors.is_empty() {
        let mut errors = f.errors;
        if errors.iter().any(|e| !e.follow_on) {
            errors.retain(|e| !e.follow_on);
        }
        return Err(dedup(errors));
    }
    Ok(f.finish())
}

fn dedup(errors: Vec<Diagnostic>) -> Vec<Diagnostic> {
    let mut out: Vec<Diagnostic> = Vec::new();
    for e in errors {
        if !out
            .iter()
            .any(|o| o.code == e.code && o.span == e.span && o.message == e.message)
        {
            out.push(e);
        }
    }
    out
}

impl<'a> Flattener<'a> {
    fn run(&mut self, model: ClassId, overrides: &[Override]) {
        let node = self.lib.get(model);
        let def = node.def.clone();
        self.model.name = node.full_name.clone();
        self.model.span = def.name.span;
        self.model.description = def.description().map(str::to_string);
        if !matches!(
            def.kind,
            ClassKind::Model | ClassKind::Block | ClassKind::Class
        ) {
            self.errors.push(
                Diagnostic::new(
                    Code::NoModel,
                    format!(
                        "`{}` is a {}, not a model",
                        node.full_name,
                        def.kind.keyword()
                    ),
                )
                .at(def.name.span)
                .with_help("choose a model or block with `--model NAME`"),
            );
            return;
        }
        if def.partial {
            self.errors.push(
                Diagnostic::new(
                    Code::NoModel,
                    format!("`{}` is partial and cannot be simulated", node.full_name),
                )
                .at(def.name.span)
                .with_help("extend it in a model that completes it, and choose that one"),
            );
            return;
        }
        let root_mod = match self.override_mod(model, overrides) {
            Ok(m) => m,
            Err(d) => {
                self.errors.push(d);
                return;
            }
        };
        let root = self.new_instance(String::new(), None, InstKind::Model);
        if let Err(d) = self.fill_instance(root, model, &root_mod) {
            self.errors.push(d);
            return;
        }
        self.complete_instance(root);
        self.model.experiment = experiment(&def);
        self.generate_connections();
        self.collect_connectors();
        self.check_binding_variability();
        self.evaluate_parameters();
        self.check_overrides(overrides);
    }

    /// Turn `--param a.b=v` overrides into one modifier tree.
    fn override_mod(&mut self, model: ClassId, overrides: &[Override]) -> Result<Mod, Diagnostic> {
        let scope = Scope {
            instance: None,
            class: model,
        };
        let mut root = Mod::default();
        for o in overrides {
            let mut cur = &mut root;
            for part in o.name.split('.') {
                cur = cur.children.entry(part.to_string()).or_default();
                cur.span = Some(o.value.span);
            }
            // Not `each`: an array value (`--param lqr.K=[1, 2]`) is split over the
            // elements of an array parameter, and a scalar still applies to every element
            // (`translate_binding` broadcasts scalars).
            cur.binding = Some(Binding {
                expr: o.value.clone(),
                scope,
                index: vec![],
            });
        }
        Ok(root)
    }

    fn check_overrides(&mut self, overrides: &[Override]) {
        for o in overrides {
            let matching: Vec<&flat::Variable> = self
                .model
                .variables
                .iter()
                .zip(&self.meta)
                .filter(|(v, m)| {
                    !m.hidden && (v.name == o.name || v.name.starts_with(&format!("{}[", o.name)))
                })
                .map(|(v, _)| v)
                .collect();
            if let Some(v) = matching
                .iter()
                .find(|v| !matches!(v.variability, Variability::Parameter))
            {
                self.errors.push(
                    Diagnostic::new(Code::InvalidUse, format!("`--param {}`: `{}` is not a parameter", o.name, v.name))
                        .at(o.value.span)
                        .with_help("only parameters can be set with --param; change the model to set other variables"),
                );
            }
        }
    }

    pub(crate) fn new_instance(
        &mut self,
        path: String,
        parent: Option<InstanceId>,
        kind: InstKind,
    ) -> InstanceId {
        self.instances.push(Instance {
            path,
            parent,
            kind,
            slots: IndexMap::new(),
            sections: Vec::new(),
            causality: Causality::None,
            variability: Variability::Continuous,
            flow: false,
            decl: Span::default(),
            classes: HashMap::new(),
            inners: std::collections::HashSet::new(),
            class_kind: None,
            protected: std::collections::HashSet::new(),
        });
        self.instances.len() - 1
    }

    /// Collect the elements of `class` (and its bases) into `inst`'s slots.
    pub(crate) fn fill_instance(
        &mut self,
        inst: InstanceId,
        class: ClassId,
        m: &Mod,
    ) -> Result<(), Diagnostic> {
        let mut decls: IndexMap<String, Decl> = IndexMap::new();
        let mut sections = Vec::new();
        let mut stack = Vec::new();
        // The modifier of a component (not of the simulated model itself, whose only
        // modifiers are `--param` overrides) comes from outside the class.
        let outside = self.instances[inst].parent.is_some();
        self.collect(
            inst,
            class,
            m,
            outside,
            &mut stack,
            &mut decls,
            &mut sections,
        )?;
        let protected = decls
            .iter()
            .filter(|(_, d)| d.protected)
            .map(|(k, _)| k.clone())
            .collect();
        let class_kind = self.lib.get(class).def.kind;
        let slots = decls
            .into_iter()
            .map(|(k, d)| (k, Slot::Pending(Rc::new(d))))
            .collect();
        let i = &mut self.instances[inst];
        i.slots = slots;
        i.sections = sections;
        i.protected = protected;
        i.class_kind = Some(class_kind);
        Ok(())
    }

    /// Instantiate every pending slot of `inst`, then translate its equations.
    pub(crate) fn complete_instance(&mut self, inst: InstanceId) {
        let names: Vec<String> = self.instances[inst].slots.keys().cloned().collect();
        for n in names {
            if let Err(d) = self.ensure_slot(inst, &n) {
                self.errors.push(d);
            }
        }
        if !matches!(
            self.instances[inst].kind,
            InstKind::Package | InstKind::Function
        ) {
            self.translate_sections(inst);
        }
    }

    /// Gather declarations (own and inherited) with merged modifiers, and the sections.
    #[allow(clippy::too_many_arguments)]
    fn collect(
        &mut self,
        inst: InstanceId,
        class: ClassId,
        m: &Mod,
        // `m` is a component's modifier (written outside the class), not an extends one.
        outside: bool,
        stack: &mut Vec<ClassId>,
        decls: &mut IndexMap<String, Decl>,
        sections: &mut Vec<Sections>,
    ) -> Result<(), Diagnostic> {
        let node = self.lib.get(class);
        let def = node.def.clone();
        if stack.contains(&class) {
            return Err(Diagnostic::new(
                Code::Cycle,
                format!("`{}` extends itself (cyclic extends)", node.full_name),
            )
            .at(def.name.span)
            .with_help("remove the extends clause that closes the cycle"));
        }
        stack.push(class);
        let start = decls.len();
        match &def.body {
            ClassBody::Long(_) => {}
            ClassBody::Short(s) => {
                let parent = self.lib.get(class).parent.unwrap_or(class);
                let base = self.lib.lookup_class_in(parent, &s.base.name, 0)?;
                let base_def = self.lib.get(base).def.clone();
                restrictions::check_extends(
                    &def,
                    &base_def,
                    &s.base.name.dotted(),
                    s.base.name.span,
                )?;
                let own = match &s.modification {
                    Some(args) => Mod::from_args(
                        args,
                        Scope {
                            instance: None,
                            class: parent,
                        },
                    )?,
                    None => Mod::default(),
                };
                let merged = modifier::merge(m, &own, &def.name.name)?;
                let r = self.collect(inst, base, &merged, outside, stack, decls, sections);
                stack.pop();
                return r;
            }
            ClassBody::Enumeration(_) => {
                stack.pop();
                return Err(unsupported("enumeration types", def.name.span));
            }
            ClassBody::Unsupported(what) => {
                stack.pop();
                return Err(unsupported(what, def.span));
            }
        }
        restrictions::check_class(&def)?;
        if let ClassBody::Long(l) = &def.body {
            if let Some((name, _)) = &l.extends_base {
                stack.pop();
                return Err(unsupported("class extension `model extends X`", name.span));
            }
            for s in &l.sections {
                if let ast::Section::External(ext) = s {
                    if !matches!(def.kind, ClassKind::Function) {
                        stack.pop();
                        return Err(Diagnostic::new(
                            Code::InvalidUse,
                            "only a function can have an `external` clause",
                        )
                        .at(ext.span));
                    }
                }
            }
        }
        let scope = Scope {
            instance: Some(inst),
            class,
        };
        for (protected, e) in def.elements() {
            match e {
                Element::Extends(ext) => {
                    let base = self
                        .lib
                        .lookup_class_in(class, &ext.base, 0)
                        .map_err(|d| d.at(ext.base.span))?;
                    let base_def = self.lib.get(base).def.clone();
                    restrictions::check_inherited_classes(
                        &def,
                        &base_def,
                        &ext.base.dotted(),
                        &self.lib.sources,
                    )?;
                    restrictions::check_extends(
                        &def,
                        &base_def,
                        &ext.base.dotted(),
                        ext.base.span,
                    )?;
                    let em = match &ext.modification {
                        Some(args) => Mod::from_args(args, scope)?,
                        None => Mod::default(),
                    };
                    let before = decls.len();
                    self.collect(inst, base, &em, false, stack, decls, sections)?;
                    // Inherited elements are protected when the extends clause is.
                    if protected {
                        for (_, d) in decls.iter_mut().skip(before) {
                            d.protected = true;
                        }
                    }
                }
                Element::Component(c) => {
                    restrictions::check_reserved_name(&c.name, "component")?;
                    if let Some(other) = def.nested_classes().find(|n| n.name.name == c.name.name) {
                        return Err(Diagnostic::new(
                            Code::Duplicate,
                            format!("`{}` is declared both as a component and as a class", c.name.name),
                        )
                        .at(c.name.span)
                        .also(other.name.span, "the class")
                        .with_help("rename the component or the class: one class cannot hold two elements of the same name (spec 4.2)"));
                    }
                    let own = match &c.modification {
                        Some(md) => Mod::from_ast(md, scope)?,
                        None => Mod::default(),
                    };
                    let mut own = own;
                    own.final_ |= c.prefixes.final_;
                    if let Some(prev) = decls.get(&c.name.name) {
                        if prev.comp.span == c.span {
                            continue; // the same declaration inherited twice (diamond)
                        }
                        if c.prefixes.redeclare {
                            // `redeclare T x` in a class body replaces the inherited `x`.
                            check_replaceable(&prev.comp, c.span)?;
                            if prev.protected != protected {
                                return Err(visibility_changed(
                                    &c.name,
                                    prev.protected,
                                    prev.comp.name.span,
                                ));
                            }
                            let mut comp = c.clone();
                            comp.condition = comp.condition.or_else(|| prev.comp.condition.clone());
                            let protected = prev.protected;
                            let base = match &prev.comp.constrainedby {
                                Some(cc) => match &cc.modification {
                                    Some(args) => Mod::from_args(
                                        args,
                                        Scope {
                                            instance: Some(inst),
                                            class: prev.class,
                                        },
                                    )?,
                                    None => Mod::default(),
                                },
                                None => prev.modifier.clone(),
                            };
                            let own = modifier::merge(&own, &base, &c.name.name)?;
                            decls.insert(
                                c.name.name.clone(),
                                Decl {
                                    comp: Rc::new(comp),
                                    class,
                                    modifier: own,
                                    protected,
                                    env: None,
                                },
                            );
                            continue;
                        }
                        return Err(Diagnostic::new(
                            Code::Duplicate,
                            format!("`{}` is declared twice", c.name.name),
                        )
                        .at(c.name.span)
                        .also(prev.comp.name.span, "first declared here")
                        .with_help("rename or remove one of the declarations"));
                    }
                    if c.type_prefixes.stream {
                        return Err(unsupported("`stream` variables", c.span));
                    }
                    decls.insert(
                        c.name.name.clone(),
                        Decl {
                            comp: Rc::new(c.clone()),
                            class,
                            modifier: own,
                            protected,
                            env: None,
                        },
                    );
                }
                Element::Class(def) if def.prefixes.redeclare => {
                    let bases = self.lib.extends_bases(class, 0);
                    for b in bases.iter() {
                        if let Some(o) = self.lib.member_class(*b, &def.name.name, 0) {
                            let od = self.lib.get(o).def.clone();
                            if od.prefixes.final_ {
                                return Err(final_redeclared(&od.name, def.name.span));
                            }
                        }
                    }
                    // `redeclare model M = ...` in a class body: inherited elements that
                    // name `M` see this class.
                    if let Some(c) = self.lib.local_class(class, &def.name.name) {
                        self.instances[inst]
                            .classes
                            .insert(def.name.name.clone(), c);
                    }
                }
                Element::Import(_) | Element::Class(_) => {}
            }
        }
        sections.push(Sections {
            def: def.clone(),
            class,
        });
        // Apply this level's modifier over everything collected here.
        for (name, child) in &m.children {
            match decls.get_index_of(name).filter(|i| *i >= start) {
                Some(i) => {
                    let redeclared = match child.redeclare.as_deref() {
                        Some(Redeclared::Component { comp, scope }) => Some((comp.clone(), *scope)),
                        _ => None,
                    };
                    let constraining = match (&redeclared, decls.get_index(i)) {
                        (Some(_), Some((_, d))) => {
                            d.comp.constrainedby.clone().map(|cc| (cc, d.class))
                        }
                        _ => None,
                    };
                    // Replaced with `constrainedby T(mods)`, only those modifiers of the
                    // original declaration carry over; without one, the declaration's own
                    // do (its type and modifiers are the constraining type, spec 7.3.2).
                    let constraining_mod = match constraining {
                        Some((cc, at)) => Some(match &cc.modification {
                            Some(args) => Mod::from_args(
                                args,
                                Scope {
                                    instance: Some(inst),
                                    class: at,
                                },
                            )?,
                            None => Mod::default(),
                        }),
                        None => None,
                    };
                    if outside {
                        if let Some((_, d)) = decls.get_index(i).filter(|(_, d)| d.protected) {
                            let full = self.lib.get(class).full_name.clone();
                            let verb = if redeclared.is_some() {
                                "redeclared"
                            } else {
                                "modified"
                            };
                            return Err(Diagnostic::new(
                                Code::InvalidUse,
                                format!("`{name}` is protected in `{full}` and cannot be {verb} from outside it"),
                            )
                            .at(child.span.unwrap_or(d.comp.name.span))
                            .also(d.comp.name.span, "declared protected here")
                            .with_help(format!(
                                "a protected element may only be modified in an `extends` clause or in its own declaration (spec 4.1); make `{name}` public, or modify it where `{full}` is extended"
                            )));
                        }
                    }
                    if let Some((_, d)) = decls.get_index_mut(i) {
                        let base = constraining_mod.as_ref().unwrap_or(&d.modifier);
                        d.modifier = modifier::merge(child, base, name)?;
                        if let Some((comp, scope)) = redeclared {
                            check_replaceable(&d.comp, child.span.unwrap_or(comp.span))?;
                            let mut new = comp.as_ref().clone();
                            new.condition = d.comp.condition.clone();
                            d.comp = Rc::new(new);
                            d.class = scope.class;
                            d.env = scope.instance;
                        }
                    }
                }
                None if matches!(child.redeclare.as_deref(), Some(Redeclared::Class { .. })) => {
                    if let Some(Redeclared::Class { def, scope }) = child.redeclare.as_deref() {
                        if outside {
                            self.check_class_redeclare_visible(class, def)?;
                        }
                        self.redeclare_class(inst, class, def, *scope)?;
                    }
                }
                None => {
                    let full = self.lib.get(class).full_name.clone();
                    let cands = decls.keys().skip(start).cloned().collect::<Vec<_>>();
                    let mut d = Diagnostic::new(
                        Code::UnknownModifier,
                        format!("`{full}` has no element `{name}` to modify"),
                    );
                    if let Some(s) = child.span {
                        d = d.at(s);
                    }
                    if let Some(s) = crate::library::closest(name, cands.into_iter()) {
                        d = d.with_help(format!("did you mean `{s}`?"));
                    }
                    stack.pop();
                    return Err(d);
                }
            }
        }
        stack.pop();
        Ok(())
    }

    /// A protected class is not redeclared from outside its class (spec 4.1).
    fn check_class_redeclare_visible(
        &mut self,
        class: ClassId,
        def: &ast::ClassDef,
    ) -> Result<(), Diagnostic> {
        let name = &def.name.name;
        let Some(original) = self.lib.member_class(class, name, 0) else {
            return Ok(());
        };
        if !self.lib.get(original).protected {
            return Ok(());
        }
        let full = self.lib.get(class).full_name.clone();
        let at = self.lib.get(original).def.name.span;
        Err(Diagnostic::new(
            Code::InvalidUse,
            format!("the class `{name}` is protected in `{full}` and cannot be redeclared from outside it"),
        )
        .at(def.name.span)
        .also(at, "declared protected here")
        .with_help(format!(
            "redeclare it in an `extends` clause of `{full}` instead, or make it public (spec 4.1)"
        )))
    }

    /// `redeclare model M = B(...)` in a modifier of `inst` (whose class is `class`): `M`
    /// stands for the new class inside `inst`. A plain alias resolves to its base; a
    /// definition with modifiers becomes a class of its own, scoped where it was written.
    fn redeclare_class(
        &mut self,
        inst: InstanceId,
        class: ClassId,
        def: &ast::ClassDef,
        scope: Scope,
    ) -> Result<(), Diagnostic> {
        let name = &def.name.name;
        let Some(original) = self.lib.member_class(class, name, 0) else {
            let full = self.lib.get(class).full_name.clone();
            return Err(Diagnostic::new(
                Code::UnknownModifier,
                format!("`{full}` has no class `{name}` to redeclare"),
            )
            .at(def.name.span));
        };
        let original_def = self.lib.get(original).def.clone();
        if original_def.prefixes.final_ {
            return Err(final_redeclared(&original_def.name, def.name.span));
        }
        if !original_def.prefixes.replaceable {
            return Err(Diagnostic::new(
                Code::InvalidUse,
                format!("`{name}` is not replaceable and cannot be redeclared"),
            )
            .at(def.name.span)
            .also(
                original_def.name.span,
                "declared here without `replaceable`",
            )
            .with_help(format!(
                "declare it `replaceable {} {name} ...`",
                original_def.kind.keyword()
            )));
        }
        let id = match &def.body {
            ClassBody::Short(sc)
                if sc.modification.is_none()
                    && sc.base.dims.is_empty()
                    && builtin_type(&sc.base.name).is_none() =>
            {
                self.lookup_class_scoped(scope, &sc.base.name)?
            }
            _ => {
                let mut def = def.clone();
                if let ClassBody::Short(sc) = &mut def.body {
                    if let Some(c) = self.replaced_class(scope.instance, &sc.base.name) {
                        // Pin the base the writer's instance sees, by its full name.
                        let full = self.lib.get(c).full_name.clone();
                        sc.base.name = global_name(&full, sc.base.name.span);
                    }
                }
                self.lib.add_detached_class(def, scope.class)
            }
        };
        self.instances[inst].classes.insert(name.clone(), id);
        Ok(())
    }

    /// Split a record's binding over its fields: `r = other` binds `r.f = other.f`, a
    /// record constructor `r = R(1, b = 2)` binds the fields in declaration order and by
    /// name (fields it leaves out keep their declarations' values).
    fn bind_record_fields(&mut self, id: InstanceId, b: &Binding) -> Result<(), Diagnostic> {
        let fields: Vec<String> = self.instances[id]
            .slots
            .iter()
            .filter_map(|(n, s)| match s {
                Slot::Pending(d)
                    if !d.protected
                        && d.comp.type_prefixes.variability != Variability::Constant =>
                {
                    Some(n.clone())
                }
                _ => None,
            })
            .collect();
        let mut values: Vec<(String, ast::Expr)> = Vec::new();
        match &b.expr.kind {
            ast::ExprKind::Ref(r) => {
                for f in &fields {
                    let mut fr = r.clone();
                    fr.parts.push(ast::RefPart {
                        ident: ast::Ident {
                            name: f.clone(),
                            span: r.span,
                        },
                        subscripts: Vec::new(),
                    });
                    values.push((
                        f.clone(),
                        ast::Expr {
                            kind: ast::ExprKind::Ref(fr),
                            span: b.expr.span,
                        },
                    ));
                }
            }
            ast::ExprKind::Call { func, args } if self.is_record_constructor(func, b.scope) => {
                if args.positional.len() > fields.len() {
                    return Err(Diagnostic::new(
                        Code::BadArguments,
                        format!(
                            "the record has {} fields, but {} values are given",
                            fields.len(),
                            args.positional.len()
                        ),
                    )
                    .at(b.expr.span));
                }
                for (f, a) in fields.iter().zip(&args.positional) {
                    values.push((f.clone(), a.clone()));
                }
                for na in &args.named {
                    if !fields.contains(&na.name.name) {
                        return Err(Diagnostic::new(
                            Code::BadArguments,
                            format!("the record has no field `{}`", na.name.name),
                        )
                        .with_help(format!("its fields are {}", fields.join(", ")))
                        .at(na.name.span));
                    }
                    values.push((na.name.name.clone(), na.value.clone()));
                }
            }
            _ => {
                return Err(unsupported(
                    "a record binding other than another record or a record constructor",
                    b.expr.span,
                ))
            }
        }
        for (f, e) in values {
            let given = Mod {
                binding: Some(Binding {
                    expr: e,
                    scope: b.scope,
                    index: b.index.clone(),
                }),
                span: Some(b.expr.span),
                ..Mod::default()
            };
            if let Some(Slot::Pending(d)) = self.instances[id].slots.get(&f).cloned() {
                let mut nd = d.as_ref().clone();
                nd.modifier = modifier::merge(&given, &nd.modifier, &f)?;
                if let Some(s) = self.instances[id].slots.get_mut(&f) {
                    *s = Slot::Pending(Rc::new(nd));
                }
            }
        }
        Ok(())
    }

    fn is_record_constructor(&mut self, func: &ast::ComponentRef, scope: Scope) -> bool {
        let names: Vec<String> = func.parts.iter().map(|p| p.ident.name.clone()).collect();
        match self.lookup_scoped(scope, func.global, &names) {
            Ok(Found::Class(c)) => matches!(
                self.lib.get(c).def.kind,
                ClassKind::Record | ClassKind::OperatorRecord
            ),
            _ => false,
        }
    }

    /// `outer T x`: the same element as the nearest enclosing instance's `inner T x`
    /// (spec 5.4), shared, not copied.
    fn instantiate_outer(
        &mut self,
        inst: InstanceId,
        comp: &ast::Component,
    ) -> Result<Node, Diagnostic> {
        let name = &comp.name.name;
        let mut up = self.instances[inst].parent;
        while let Some(a) = up {
            let is_inner = match self.instances[a].slots.get(name) {
                Some(Slot::Pending(d)) => d.comp.prefixes.inner,
                Some(_) => self.instances[a].inners.contains(name),
                None => false,
            };
            if is_inner {
                let Some(node) = self.ensure_slot(a, name)? else {
                    return Err(Diagnostic::new(
                        Code::InvalidUse,
                        format!("the `inner {name}` that `outer {name}` refers to is a disabled conditional component"),
                    )
                    .at(comp.name.span));
                };
                self.set_slot(inst, name, node.clone());
                return Ok(node);
            }
            up = self.instances[a].parent;
        }
        let path = child_path(&self.instances[inst].path, name);
        Err(Diagnostic::new(
            Code::UnknownName,
            format!(
                "`outer {name}` (`{path}`) has no matching `inner {name}` in an enclosing model"
            ),
        )
        .at(comp.name.span)
        .with_help(format!(
            "declare `inner {} {name}` in the model you simulate",
            comp.type_spec.name.dotted()
        )))
    }

    /// The class a non-global name's first part stands for as redeclared in `inst`.
    fn replaced_class(&self, inst: Option<InstanceId>, name: &ast::Name) -> Option<ClassId> {
        if name.global {
            return None;
        }
        let first = name.parts.first()?;
        self.instances[inst?].classes.get(&first.name).copied()
    }

    /// Look a class name up from `scope`: a replaceable class as redeclared in the scope's
    /// instance first, then lexically (spec 7.3: redeclared classes replace the element).
    pub(crate) fn lookup_class_scoped(
        &mut self,
        scope: Scope,
        name: &ast::Name,
    ) -> Result<ClassId, Diagnostic> {
        match self.lookup_scoped(scope, name.global, &name_parts(name))? {
            Found::Class(c) => Ok(c),
            _ => Err(Diagnostic::new(
                Code::UnknownClass,
                format!("`{}` is not a class", name.dotted()),
            )
            .at(name.span)),
        }
        .map_err(|d| if d.span.is_none() { d.at(name.span) } else { d })
    }

    /// Lexical lookup of `parts` from `scope`, seeing the scope instance's redeclared
    /// classes.
    pub(crate) fn lookup_scoped(
        &mut self,
        scope: Scope,
        global: bool,
        parts: &[String],
    ) -> Result<Found, Diagnostic> {
        if let (false, Some(inst), Some(first)) = (global, scope.instance, parts.first()) {
            if let Some(c) = self.instances[inst].classes.get(first).copied() {
                return self
                    .lib
                    .resolve_members_from(c, &parts[1..], 0, Some(scope.class));
            }
        }
        if global {
            self.lib
                .lookup_in_from(None, true, parts, 0, Some(scope.class))
        } else {
            self.lib.lookup_in(Some(scope.class), false, parts, 0)
        }
    }

    /// Make sure slot `name` of `inst` is instantiated and return its node.
    pub(crate) fn ensure_slot(
        &mut self,
        inst: InstanceId,
        name: &str,
    ) -> Result<Option<Node>, Diagnostic> {
        let slot = match self.instances[inst].slots.get(name) {
            None => return Ok(None),
            Some(s) => s.clone(),
        };
        match slot {
            Slot::Done(n) => Ok(Some(n)),
            Slot::Disabled => Ok(None),
            Slot::Failed => Err(Diagnostic::new(Code::InvalidUse, format!("`{name}` could not be instantiated")).follow_on()),
            Slot::Busy(span) => Err(Diagnostic::new(Code::Cycle, format!("`{name}` depends on itself (its size or type needs its own value)"))
                .at(span)
                .with_help("break the cycle: give the size as a literal or a parameter that does not depend on this component")),
            Slot::Pending(decl) => {
                if let Some(s) = self.instances[inst].slots.get_mut(name) {
                    *s = Slot::Busy(decl.comp.name.span);
                }
                if decl.comp.prefixes.inner {
                    self.instances[inst].inners.insert(name.to_string());
                }
                let before = self.model.variables.len();
                let r = self.instantiate(inst, &decl);
                match r {
                    Ok(Some(node)) => Ok(Some(node)),
                    Ok(None) => {
                        if let Some(s) = self.instances[inst].slots.get_mut(name) {
                            *s = Slot::Disabled;
                        }
                        Ok(None)
                    }
                    Err(d) => {
                        if let Some(s) = self.instances[inst].slots.get_mut(name) {
                            *s = Slot::Failed;
                        }
                        // Its variables' missing values are consequences, not new errors.
                        self.failed_vars.extend(before..self.model.variables.len());
                        Err(d)
                    }
                }
            }
        }
    }

    fn set_slot(&mut self, inst: InstanceId, name: &str, node: Node) {
        if let Some(s) = self.instances[inst].slots.get_mut(name) {
            *s = Slot::Done(node);
        }
    }

    /// Instantiate one declaration. `None` for a disabled conditional component.
    fn instantiate(&mut self, inst: InstanceId, decl: &Decl) -> Result<Option<Node>, Diagnostic> {
        let comp = decl.comp.clone();
        if comp.prefixes.outer {
            return self.instantiate_outer(inst, &comp).map(Some);
        }
        let scope = Scope {
            instance: Some(inst),
            class: decl.class,
        };
        if let Some(cond) = &comp.condition {
            let v = self.eval_expr(cond, scope)?;
            match v {
                Value::Bool(true) => {}
                Value::Bool(false) => return Ok(None),
                other => {
                    return Err(Diagnostic::new(
                        Code::TypeMismatch,
                        format!(
                            "the condition of `{}` is {other}, not a Boolean",
                            comp.name.name
                        ),
                    )
                    .at(cond.span))
                }
            }
        }
        let type_scope = Scope {
            instance: decl.env.or(Some(inst)),
            class: decl.class,
        };
        let ty = self.resolve_type(type_scope, &comp.type_spec)?;
        self.check_component_type(&comp, &ty)?;
        let mut dims = Vec::new();
        let given = self
            .argument_sizes
            .get(&(inst, comp.name.name.clone()))
            .cloned();
        for (position, d) in comp.dims.iter().enumerate() {
            match (d, given.as_ref().and_then(|g| g.get(position))) {
                (ast::Subscript::Colon(_), Some(n)) => dims.push(*n),
                _ => dims.push(self.eval_dim(d, position, scope, &decl.modifier)?),
            }
        }
        dims.extend(ty.dims.iter().copied());
        let m = modifier::merge(&decl.modifier, &ty.modifier, &comp.name.name)?;
        let path = child_path(&self.instances[inst].path, &comp.name.name);
        let outer = &self.instances[inst];
        let variability = max_variability(
            max_variability(comp.type_prefixes.variability, ty.variability),
            outer.variability,
        );
        let causality = if comp.type_prefixes.causality != Causality::None {
            comp.type_prefixes.causality
        } else {
            ty.causality
        };
        let flow = comp.type_prefixes.flow || ty.flow || outer.flow;
        let info = CompInfo {
            name: comp.name.name.clone(),
            path,
            variability,
            causality,
            flow,
            connector: ty.connector,
            protected: decl.protected,
            description: comp.description.clone(),
            span: comp.name.span,
            decl_span: comp.span,
            enumeration: ty.enumeration.clone(),
        };
        let connector_class = match ty.base {
            TypeBase::Class(c, _) if ty.connector => Some(self.lib.get(c).name.clone()),
            TypeBase::Scalar(_) if ty.connector => Some(comp.type_spec.name.dotted()),
            _ => None,
        };
        let node = match ty.base {
            TypeBase::Scalar(st) => self
                .instantiate_scalar(inst, &info, st, &dims, &m)
                .map(Some),
            TypeBase::Class(c, kind) => {
                let ikind = match kind {
                    ClassKind::Connector | ClassKind::ExpandableConnector => InstKind::Connector,
                    ClassKind::Record | ClassKind::OperatorRecord => InstKind::Record,
                    ClassKind::Model | ClassKind::Block | ClassKind::Class => InstKind::Model,
                    other => {
                        return Err(Diagnostic::new(
                            Code::InvalidUse,
                            format!(
                                "`{}` is a {}; a component cannot have that type",
                                comp.type_spec.name.dotted(),
                                other.keyword()
                            ),
                        )
                        .at(comp.type_spec.span)
                        .with_help(
                            "declare components of model, block, connector, record or type classes",
                        ));
                    }
                };
                if kind == ClassKind::ExpandableConnector {
                    return Err(unsupported("expandable connectors", comp.type_spec.span));
                }
                self.depth += 1;
                if self.depth > MAX_DEPTH {
                    self.depth -= 1;
                    return Err(Diagnostic::new(
                        Code::Cycle,
                        format!(
                            "`{}` contains itself (recursive components)",
                            comp.type_spec.name.dotted()
                        ),
                    )
                    .at(comp.type_spec.span));
                }
                let r = self.instantiate_structured(inst, &info, c, ikind, &dims, &m);
                self.depth -= 1;
                r.map(Some)
            }
        }?;
        if let Some(n) = &node {
            if ty.connector
                && !decl.protected
                && self.instances[inst].class_kind == Some(ClassKind::Block)
            {
                self.check_block_connector(inst, &comp.name.name, n, comp.name.span)?;
            }
            self.record_connector(inst, &info, &comp, connector_class, n);
        }
        Ok(node)
    }

    fn instantiate_structured(
        &mut self,
        parent: InstanceId,
        info: &CompInfo,
        class: ClassId,
        kind: InstKind,
        dims: &[usize],
        m: &Mod,
    ) -> Result<Node, Diagnostic> {
        // A record bound as a whole (`r = other`, `r = R(a = 1)`) binds each field.
        if let Some(b) = &m.binding {
            if kind != InstKind::Record {
                return Err(Diagnostic::new(
                    Code::InvalidUse,
                    format!(
                        "`{}` is a {} component and cannot have a binding equation",
                        info.name,
                        self.lib.get(class).def.kind.keyword()
                    ),
                )
                .at(b.expr.span)
                .with_help("bind its variables instead, e.g. `c(x = ...)`"));
            }
            if !dims.is_empty() {
                return Err(unsupported(
                    "a binding equation on an array of records",
                    b.expr.span,
                ));
            }
        }
        let mut ids = Vec::new();
        let mut items = Vec::new();
        for idx in indices(dims) {
            let path = format!("{}{}", info.path, index_suffix(&idx));
            let id = self.new_instance(path, Some(parent), kind);
            {
                let i = &mut self.instances[id];
                i.causality = info.causality;
                i.variability = info.variability;
                i.flow = info.flow;
                i.decl = info.span;
            }
            let em = if dims.is_empty() {
                m.clone()
            } else {
                modifier::element_of(m, &idx)
            };
            match em.binding.clone() {
                Some(b) => {
                    let mut fields = em.clone();
                    fields.binding = None;
                    self.fill_instance(id, class, &fields)?;
                    self.bind_record_fields(id, &b)?;
                }
                None => self.fill_instance(id, class, &em)?,
            }
            ids.push(id);
            items.push(Node::Inst(id));
        }
        let node = if dims.is_empty() {
            items
                .pop()
                .unwrap_or(Node::Array(vec![0], std::rc::Rc::new(vec![])))
        } else {
            Node::Array(dims.to_vec(), std::rc::Rc::new(items))
        };
        self.set_slot(parent, &info.name, node.clone());
        for id in ids {
            self.complete_instance(id);
        }
        Ok(node)
    }

    /// Resolve a type name through short class definitions to a scalar or a class.
    pub(crate) fn resolve_type(
        &mut self,
        type_scope: Scope,
        spec: &ast::TypeSpec,
    ) -> Result<TypeInfo, Diagnostic> {
        let scope = type_scope.class;
        let mut info = TypeInfo {
            base: TypeBase::Scalar(ScalarType::Real),
            modifier: Mod::default(),
            dims: Vec::new(),
            causality: Causality::None,
            variability: Variability::Continuous,
            flow: false,
            connector: false,
            enumeration: None,
        };
        // Dimensions written on the declaration's type (`Integer[n] s`) are evaluated where
        // the declaration is, as those after its name are (`n` may be a function input).
        for (position, d) in spec.dims.iter().enumerate() {
            info.dims
                .push(self.eval_dim(d, position, type_scope, &Mod::default())?);
        }
        let mut name = spec.name.clone();
        let mut scope = scope;
        for _ in 0..32 {
            if let Some(st) = builtin_type(&name) {
                info.base = TypeBase::Scalar(st);
                return Ok(info);
            }
            let c = if name.span == spec.name.span {
                // The declared name itself: redeclared classes of the instance apply.
                self.lookup_class_scoped(type_scope, &name)
            } else {
                self.lib.lookup_class_in(scope, &name, 0)
            }
            .map_err(|d| d.at(name.span))?;
            let node = self.lib.get(c);
            let def = node.def.clone();
            let parent = node.parent.unwrap_or(c);
            if matches!(
                def.kind,
                ClassKind::Connector | ClassKind::ExpandableConnector
            ) {
                info.connector = true;
            }
            match &def.body {
                ClassBody::Short(s) => {
                    let own = match &s.modification {
                        Some(args) => Mod::from_args(
                            args,
                            Scope {
                                instance: None,
                                class: parent,
                            },
                        )?,
                        None => Mod::default(),
                    };
                    info.modifier = modifier::merge(&info.modifier, &own, &def.name.name)?;
                    if info.causality == Causality::None {
                        info.causality = s.causality;
                    }
                    let lex = Scope {
                        instance: None,
                        class: parent,
                    };
                    for (position, d) in s.base.dims.iter().enumerate() {
                        info.dims
                            .push(self.eval_dim(d, position, lex, &Mod::default())?);
                    }
                    name = s.base.name.clone();
                    scope = parent;
                }
                ClassBody::Long(l) if def.kind == ClassKind::Type => {
                    // `type T extends Real(...); end T;`
                    let ext = l.sections.iter().find_map(|s| match s {
                        ast::Section::Elements { elements, .. } => {
                            elements.iter().find_map(|e| match e {
                                Element::Extends(x) => Some(x.clone()),
                                _ => None,
                            })
                        }
                        _ => None,
                    });
                    match ext {
                        Some(x) => {
                            let own = match &x.modification {
                                Some(args) => Mod::from_args(
                                    args,
                                    Scope {
                                        instance: None,
                                        class: c,
                                    },
                                )?,
                                None => Mod::default(),
                            };
                            info.modifier = modifier::merge(&info.modifier, &own, &def.name.name)?;
                            name = x.base.clone();
                            scope = c;
                        }
                        None => {
                            return Err(Diagnostic::new(
                                Code::InvalidUse,
                                format!("type `{}` has no base type", def.name.name),
                            )
                            .at(def.name.span))
                        }
                    }
                }
                ClassBody::Enumeration(e) => {
                    restrictions::check_enumeration(e)?;
                    info.base = TypeBase::Scalar(ScalarType::Integer);
                    info.enumeration =
                        Some(e.literals.iter().map(|(l, _)| l.name.clone()).collect());
                    return Ok(info);
                }
                _ => {
                    info.base = TypeBase::Class(c, def.kind);
                    return Ok(info);
                }
            }
        }
        Err(Diagnostic::new(
            Code::Cycle,
            format!(
                "the type `{}` is defined in terms of itself",
                spec.name.dotted()
            ),
        )
        .at(spec.span))
    }

    /// Evaluate the array dimension at `position` (0-based) to a size; `:` takes the size
    /// of that dimension from the binding (`K[:, :] = [1, 2, 3]` is 1 x 3).
    fn eval_dim(
        &mut self,
        d: &ast::Subscript,
        position: usize,
        scope: Scope,
        m: &Mod,
    ) -> Result<usize, Diagnostic> {
        match d {
            ast::Subscript::Colon(span) => {
                if let Some(b) = &m.binding {
                    let v = self.translate(&b.expr, b.scope, &[])?;
                    if let Some(n) = v.dims().get(position) {
                        return Ok(*n);
                    }
                }
                Err(unsupported(
                    "array dimension `:` without a binding that gives the size",
                    *span,
                ))
            }
            ast::Subscript::Expr(e) => {
                if let Some(n) = self.enumeration_size(e, scope) {
                    return Ok(n);
                }
                let v = self.eval_expr(e, scope)?;
                match v.as_i64() {
                    Some(n) if n >= 0 => Ok(n as usize),
                    _ => Err(Diagnostic::new(
                        Code::TypeMismatch,
                        format!("an array size must be a non-negative Integer, but this is {v}"),
                    )
                    .at(e.span)),
                }
            }
        }
    }

    /// The number of values of a dimension written as a type: `Real x[E]` with `E` an
    /// enumeration, or `Boolean` (spec 10.1).
    fn enumeration_size(&mut self, e: &ast::Expr, scope: Scope) -> Option<usize> {
        let ast::ExprKind::Ref(r) = &e.kind else {
            return None;
        };
        if r.parts.iter().any(|p| !p.subscripts.is_empty()) {
            return None;
        }
        if let Some(inst) = scope.instance {
            if r.parts.len() == 1
                && self.instances[inst]
                    .slots
                    .contains_key(&r.parts[0].ident.name)
            {
                return None;
            }
        }
        let names: Vec<String> = r.parts.iter().map(|p| p.ident.name.clone()).collect();
        if names == ["Boolean"] {
            return Some(2);
        }
        match self.lookup_scoped(scope, r.global, &names) {
            Ok(Found::Class(c)) => self.lib.enumeration_literals(c).map(|l| l.len()),
            _ => None,
        }
    }

    /// Evaluate an expression that must be constant now (sizes, conditions, ranges).
    pub(crate) fn eval_expr(&mut self, e: &ast::Expr, scope: Scope) -> Result<Value, Diagnostic> {
        self.eval_expr_iters(e, scope, &[])
    }

    pub(crate) fn eval_expr_iters(
        &mut self,
        e: &ast::Expr,
        scope: Scope,
        iters: &[(String, Value)],
    ) -> Result<Value, Diagnostic> {
        let v = self.translate(e, scope, iters)?;
        let Some(s) = v.scalar() else {
            return Err(Diagnostic::new(
                Code::TypeMismatch,
                "expected a scalar here, found an array",
            )
            .at(e.span));
        };
        self.eval_flat(&s)
            .map_err(|err| self.eval_error(err, e.span))
    }

    /// Evaluate a flat expression using parameter values; user functions it calls run in
    /// the function interpreter.
    pub(crate) fn eval_flat(&mut self, e: &Expr) -> Result<Value, EvalError> {
        if !calls_user_function(e) {
            return eval::eval(e, &mut |v| self.param_value(v));
        }
        let interpreter = self.function_interpreter();
        eval::eval_calls(e, &mut |v| self.param_value(v), &|name, args, output| {
            interpreter.call_named(name, args, output)
        })
    }

    /// An interpreter over the functions prepared so far (rebuilt when one is added).
    fn function_interpreter(&mut self) -> Rc<crate::solve::functions::Interpreter> {
        let generation = self.functions_prepared;
        if let Some((g, i)) = &self.interpreter {
            if *g == generation {
                return i.clone();
            }
        }
        let functions = self.build_functions().into_values().collect();
        let i = Rc::new(crate::solve::functions::Interpreter::for_functions(
            functions,
        ));
        self.interpreter = Some((generation, i.clone()));
        i
    }

    pub(crate) fn eval_error(&self, err: EvalError, span: Span) -> Diagnostic {
        match err {
            EvalError::NotConstant(v) => {
                let name = self
                    .model
                    .variables
                    .get(v)
                    .map(|x| x.name.clone())
                    .unwrap_or_default();
                Diagnostic::new(Code::NotConstant, format!("this must be known before simulation, but it depends on `{name}`, which is not a parameter or constant"))
                    .at(span)
                    .with_help(format!("declare `{name}` as a parameter, or use a parameter expression here"))
            }
            EvalError::TimeVarying(what) => Diagnostic::new(
                Code::NotConstant,
                format!("this must be known before simulation, but it uses `{what}`"),
            )
            .at(span),
            EvalError::Invalid(msg) => {
                Diagnostic::new(Code::Evaluation, format!("cannot evaluate: {msg}")).at(span)
            }
            EvalError::Cycle(msg) => Diagnostic::new(Code::Cycle, msg).at(span).with_help(
                "give one of these parameters a value that does not depend on the others",
            ),
            EvalError::Unsupported(what) => unsupported(&what, span)
                .with_help("write the value as an expression of parameters and built-in functions, or compute it in an equation"),
        }
    }

    /// The value of a parameter or constant (memoised; cycles are errors).
    pub(crate) fn param_value(&mut self, v: VarId) -> Result<Value, EvalError> {
        let var = &self.model.variables[v];
        if let Some(val) = &var.value {
            return Ok(val.clone());
        }
        if !matches!(
            var.variability,
            Variability::Parameter | Variability::Constant
        ) || var.fixed == Some(false)
        {
            return Err(EvalError::NotConstant(v));
        }
        if self.evaluating.contains(&v) {
            let names: Vec<String> = self
                .evaluating
                .iter()
                .map(|i| self.model.variables[*i].name.clone())
                .collect();
            return Err(EvalError::Cycle(format!(
                "parameters depend on each other in a cycle: {} -> {}",
                names.join(" -> "),
                var.name
            )));
        }
        let expr = match (&var.binding, &var.start) {
            (Some(b), _) => b.clone(),
            (None, Some(s)) => s.clone(),
            (None, None) => return Err(EvalError::Invalid(format!("`{}` has no value", var.name))),
        };
        self.evaluating.push(v);
        let r = self.eval_flat(&expr);
        self.evaluating.pop();
        let val = r?;
        let val = coerce(self.model.variables[v].ty, val).map_err(EvalError::Invalid)?;
        self.model.variables[v].value = Some(val.clone());
        Ok(val)
    }

    /// Evaluate every parameter and constant; report those without a value.
    fn evaluate_parameters(&mut self) {
        for v in 0..self.model.variables.len() {
            let var = &self.model.variables[v];
            if !matches!(
                var.variability,
                Variability::Parameter | Variability::Constant
            ) || self.meta[v].hidden
                || self.failed_vars.contains(&v)
            {
                // (A failed component's values are consequences, not new errors.)
                continue;
            }
            if var.binding.is_none() && var.start.is_none() && var.fixed != Some(false) {
                let (name, span) = (var.name.clone(), var.span);
                self.errors.push(
                    Diagnostic::new(Code::MissingValue, format!("parameter `{name}` has no value"))
                        .at(span)
                        .with_help(format!("give it a value in the declaration (`= ...`), in a modifier, or with `--param {name}=VALUE`")),
                );
                continue;
            }
            if var.fixed == Some(false) {
                continue;
            }
            match self.param_value(v) {
                Ok(_) => {}
                Err(EvalError::NotConstant(_)) | Err(EvalError::TimeVarying(_)) => {
                    // A parameter bound to a non-constant expression: computed at initialisation.
                }
                Err(e) => {
                    // At the value's text (the user's modifier or --param), not the
                    // library declaration it modifies.
                    let var = &self.model.variables[v];
                    let span = var.spans.binding.unwrap_or(var.span);
                    self.errors.push(self.eval_error(e, span));
                }
            }
        }
    }

    /// Drop hidden (package and function) variables and renumber references.
    fn finish(mut self) -> FlatModel {
        let functions = self.build_functions();
        let mut map = vec![usize::MAX; self.model.variables.len()];
        let mut kept = Vec::new();
        for (i, v) in std::mem::take(&mut self.model.variables)
            .into_iter()
            .enumerate()
        {
            if !self.meta[i].hidden {
                map[i] = kept.len();
                kept.push(v);
            }
        }
        self.model.variables = kept;
        let mut m = self.model;
        remap_model(&mut m, &map);
        for c in &mut m.connectors {
            for v in &mut c.variables {
                *v = map.get(*v).copied().unwrap_or(*v);
            }
        }
        m.functions = functions;
        m
    }

    /// The hidden instance holding a package's constants.
    pub(crate) fn package_instance(&mut self, class: ClassId) -> Result<InstanceId, Diagnostic> {
        if let Some(i) = self.packages.get(&class) {
            return Ok(*i);
        }
        let path = self.lib.get(class).full_name.clone();
        let id = self.new_instance(path, None, InstKind::Package);
        self.packages.insert(class, id);
        self.fill_instance(id, class, &Mod::default())?;
        Ok(id)
    }

    /// Create the scalar variables of a component of a built-in type.
    fn instantiate_scalar(
        &mut self,
        inst: InstanceId,
        info: &CompInfo,
        st: ScalarType,
        dims: &[usize],
        m: &Mod,
    ) -> Result<Node, Diagnostic> {
        let hidden = matches!(
            self.instances[inst].kind,
            InstKind::Package | InstKind::Function
        );
        let in_connector = info.connector || self.in_connector(inst);
        let top_level_input =
            info.causality == Causality::Input && self.is_top_level_interface(inst);
        let mut vars = Vec::new();
        for idx in indices(dims) {
            let mut v = flat::Variable::new(
                format!("{}{}", info.path, index_suffix(&idx)),
                st,
                info.span,
            );
            v.variability = info.variability;
            v.causality = info.causality;
            v.flow = info.flow;
            v.protected = info.protected;
            v.description = info.description.clone();
            v.top_level_input = top_level_input;
            if let Some(lits) = &info.enumeration {
                // An enumeration's start defaults to its first literal (spec 4.9.5).
                v.start = Some(Expr::Integer(1));
                v.min = Some(Expr::Integer(1));
                v.max = Some(Expr::Integer(lits.len() as i64));
                v.enumeration = Some(lits.clone());
            }
            if hidden
                && v.variability == Variability::Continuous
                && self.instances[inst].kind == InstKind::Package
            {
                // Package-level variables are only usable as constants.
                v.variability = Variability::Constant;
            }
            self.model.variables.push(v);
            self.meta.push(VarMeta {
                owner: inst,
                hidden,
                in_connector,
                bound: false,
            });
            vars.push((self.model.variables.len() - 1, idx));
        }
        let node = if dims.is_empty() {
            Node::Var(vars[0].0)
        } else {
            Node::Array(
                dims.to_vec(),
                std::rc::Rc::new(vars.iter().map(|(v, _)| Node::Var(*v)).collect()),
            )
        };
        self.set_slot(inst, &info.name, node.clone());
        let is_function = self.instances[inst].kind == InstKind::Function;
        for (v, idx) in vars {
            let em = if dims.is_empty() {
                m.clone()
            } else {
                modifier::element_of(m, &idx)
            };
            self.apply_attributes(v, st, &em)?;
            if let Some(b) = &em.binding {
                let e = self.translate_binding(b, info.decl_span)?;
                self.check_assign_type(v, &e, b.expr.span)?;
                let var = &self.model.variables[v];
                if matches!(
                    var.variability,
                    Variability::Parameter | Variability::Constant
                ) || is_function
                    || hidden
                {
                    self.model.variables[v].binding = Some(e);
                    self.model.variables[v].spans.binding = Some(b.expr.span);
                } else {
                    self.meta[v].bound = true;
                    let context = self.instances[inst].path.clone();
                    self.model.equations.push(flat::Equation::Equal {
                        lhs: Expr::Var(v),
                        rhs: e,
                        origin: flat::Origin {
                            span: b.expr.span,
                            context,
                        },
                    });
                }
            }
        }
        Ok(node)
    }

    /// Translate a binding to a scalar, selecting the element given by its index.
    pub(crate) fn translate_binding(
        &mut self,
        b: &Binding,
        _decl: Span,
    ) -> Result<Expr, Diagnostic> {
        let v = self.translate(&b.expr, b.scope, &[])?;
        if b.index.is_empty() {
            let dims = v.dims();
            return v.scalar().ok_or_else(|| {
                Diagnostic::new(
                    Code::TypeMismatch,
                    format!(
                        "expected a scalar value, found an array of size {}",
                        expr::show_dims(&dims)
                    ),
                )
                .at(b.expr.span)
                .with_help("bind a scalar, or declare the component as an array")
            });
        }
        match v {
            expr::Val::S(e) => Ok(e), // a scalar for every element (accepted like `each`)
            expr::Val::A(dims, items) => {
                if dims.len() < b.index.len() {
                    return Err(Diagnostic::new(
                        Code::TypeMismatch,
                        format!(
                            "the value has {} dimension(s) but the component needs {}",
                            dims.len(),
                            b.index.len()
                        ),
                    )
                    .at(b.expr.span));
                }
                let mut flat_index = 0;
                let mut stride = items.len();
                for (k, i) in b.index.iter().enumerate() {
                    stride /= dims[k].max(1);
                    if *i == 0 || *i > dims[k] {
                        return Err(Diagnostic::new(
                            Code::TypeMismatch,
                            format!(
                                "the value has size {} in dimension {} but element {} is needed",
                                dims[k],
                                k + 1,
                                i
                            ),
                        )
                        .at(b.expr.span));
                    }
                    flat_index += (i - 1) * stride;
                }
                if dims.len() != b.index.len() {
                    return Err(Diagnostic::new(
                        Code::TypeMismatch,
                        format!(
                            "the value's size {:?} does not match the component's array size",
                            dims
                        ),
                    )
                    .at(b.expr.span));
                }
                items.get(flat_index).cloned().ok_or_else(|| {
                    Diagnostic::new(Code::BadSubscript, "index out of range").at(b.expr.span)
                })
            }
        }
    }

    /// Apply attribute modifiers (`start`, `fixed`, `unit`, ...) to a scalar variable.
    fn apply_attributes(&mut self, v: VarId, st: ScalarType, m: &Mod) -> Result<(), Diagnostic> {
        for (attr, am) in &m.children {
            if !am.children.is_empty() {
                let span = am.span.unwrap_or_default();
                return Err(Diagnostic::new(
                    Code::UnknownModifier,
                    format!("the attribute `{attr}` has no elements to modify"),
                )
                .at(span));
            }
            let Some(b) = &am.binding else { continue };
            let allowed: &[&str] = match st {
                ScalarType::Real => &[
                    "start",
                    "fixed",
                    "min",
                    "max",
                    "nominal",
                    "unit",
                    "displayUnit",
                    "quantity",
                    "stateSelect",
                    "unbounded",
                ],
                ScalarType::Integer => &["start", "fixed", "min", "max", "quantity"],
                ScalarType::Boolean => &["start", "fixed", "quantity"],
                ScalarType::String => &["start", "fixed", "quantity"],
            };
            if !allowed.contains(&attr.as_str()) {
                let span = am.span.unwrap_or(b.expr.span);
                let mut d = Diagnostic::new(
                    Code::UnknownModifier,
                    format!("`{}` has no attribute `{attr}`", st.keyword()),
                )
                .at(span);
                d = match crate::library::closest(attr, allowed.iter().map(|s| s.to_string())) {
                    Some(s) => d.with_help(format!(
                        "did you mean `{s}`? ({} has: {})",
                        st.keyword(),
                        allowed.join(", ")
                    )),
                    None => d.with_help(format!(
                        "{} has the attributes {}",
                        st.keyword(),
                        allowed.join(", ")
                    )),
                };
                return Err(d);
            }
            match attr.as_str() {
                "stateSelect" => {
                    let e = self.translate_binding(b, b.expr.span)?;
                    let val = self
                        .eval_flat(&e)
                        .map_err(|err| self.eval_error(err, b.expr.span))?;
                    let s = match val {
                        Value::Integer(k @ 1..=5) => flat::StateSelect::from_index(k as usize),
                        _ => None,
                    };
                    self.model.variables[v].state_select = s.ok_or_else(|| {
                        Diagnostic::new(Code::TypeMismatch, "stateSelect must be one of StateSelect.never, .avoid, .default, .prefer, .always").at(b.expr.span)
                    })?;
                }
                "unit" | "displayUnit" | "quantity" => {
                    let e = self.translate_binding(b, b.expr.span)?;
                    let val = self
                        .eval_flat(&e)
                        .map_err(|err| self.eval_error(err, b.expr.span))?;
                    let Value::String(s) = val else {
                        return Err(Diagnostic::new(
                            Code::TypeMismatch,
                            format!("`{attr}` must be a String"),
                        )
                        .at(b.expr.span));
                    };
                    let var = &mut self.model.variables[v];
                    match attr.as_str() {
                        "unit" => {
                            var.unit = Some(s);
                            var.spans.unit = Some(b.expr.span);
                        }
                        "displayUnit" => {
                            var.display_unit = Some(s);
                            var.spans.display_unit = Some(b.expr.span);
                        }
                        _ => {}
                    }
                }
                "fixed" => {
                    let e = self.translate_binding(b, b.expr.span)?;
                    let val = self
                        .eval_flat(&e)
                        .map_err(|err| self.eval_error(err, b.expr.span))?;
                    let Value::Bool(x) = val else {
                        return Err(Diagnostic::new(
                            Code::TypeMismatch,
                            format!("`fixed` must be a Boolean, not {val}"),
                        )
                        .at(b.expr.span));
                    };
                    self.model.variables[v].fixed = Some(x);
                    self.model.variables[v].spans.fixed = Some(b.expr.span);
                }
                "unbounded" => {}
                _ => {
                    let e = self.translate_binding(b, b.expr.span)?;
                    self.check_assign_type(v, &e, b.expr.span)?;
                    let var = &mut self.model.variables[v];
                    let span = Some(b.expr.span);
                    match attr.as_str() {
                        "start" => (var.start, var.spans.start) = (Some(e), span),
                        "min" => (var.min, var.spans.min) = (Some(e), span),
                        "max" => (var.max, var.spans.max) = (Some(e), span),
                        "nominal" => (var.nominal, var.spans.nominal) = (Some(e), span),
                        _ => {}
                    }
                }
            }
        }
        Ok(())
    }

    /// Is `e` of a type that can be assigned to variable `v`?
    pub(crate) fn check_assign_type(
        &self,
        v: VarId,
        e: &Expr,
        span: Span,
    ) -> Result<(), Diagnostic> {
        let vt = self.model.variables[v].ty;
        let et = self.type_of(e);
        if compatible(vt, et) {
            Ok(())
        } else {
            Err(Diagnostic::new(
                Code::TypeMismatch,
                format!(
                    "`{}` is {} but the value is {}",
                    self.model.variables[v].name,
                    article(vt),
                    article(et)
                ),
            )
            .at(span))
        }
    }

    /// The scalar type of a flat expression.
    pub(crate) fn type_of(&self, e: &Expr) -> ScalarType {
        use crate::ast::BinOp::*;
        match e {
            Expr::Real(_) | Expr::Time => ScalarType::Real,
            Expr::Integer(_) => ScalarType::Integer,
            Expr::Bool(_) => ScalarType::Boolean,
            Expr::String(_) => ScalarType::String,
            Expr::Var(v) => self
                .model
                .variables
                .get(*v)
                .map(|x| x.ty)
                .unwrap_or(ScalarType::Real),
            Expr::Unary(ast::UnOp::Not, _) => ScalarType::Boolean,
            Expr::Unary(_, a) => self.type_of(a),
            Expr::Binary(op, a, b) => match op {
                Eq | Ne | Lt | Le | Gt | Ge | And | Or => ScalarType::Boolean,
                Div | ElemDiv => ScalarType::Real,
                _ => {
                    let (ta, tb) = (self.type_of(a), self.type_of(b));
                    if ta == ScalarType::String || tb == ScalarType::String {
                        ScalarType::String
                    } else if ta == ScalarType::Integer && tb == ScalarType::Integer {
                        ScalarType::Integer
                    } else {
                        ScalarType::Real
                    }
                }
            },
            Expr::If(branches, other) => {
                let mut t = self.type_of(other);
                for (_, b) in branches {
                    if self.type_of(b) == ScalarType::Real {
                        t = ScalarType::Real;
                    }
                }
                t
            }
            Expr::Builtin(b, args) => {
                use flat::Builtin::*;
                match b {
                    Edge | Change | Initial | Terminal | Sample => ScalarType::Boolean,
                    Pre | NoEvent | Abs | Min | Max | Mod | Rem | Div => args
                        .iter()
                        .map(|a| self.type_of(a))
                        .fold(ScalarType::Integer, |acc, t| {
                            if t == ScalarType::Integer && acc == ScalarType::Integer {
                                acc
                            } else {
                                t
                            }
                        }),
                    Sign | IntegerOf => ScalarType::Integer,
                    Smooth => args
                        .get(1)
                        .map(|a| self.type_of(a))
                        .unwrap_or(ScalarType::Real),
                    _ => ScalarType::Real,
                }
            }
            Expr::Call { name, .. } if name == "String" => ScalarType::String,
            Expr::Call { name, output, .. } => self
                .function_output_type(name, *output)
                .unwrap_or(ScalarType::Real),
        }
    }

    /// Inside a connector instance (at any depth)?
    fn in_connector(&self, mut inst: InstanceId) -> bool {
        loop {
            let i = &self.instances[inst];
            if i.kind == InstKind::Connector {
                return true;
            }
            match i.parent {
                Some(p) if i.kind == InstKind::Record => inst = p,
                _ => return false,
            }
        }
    }

    /// Is `inst` the model itself or a connector/record reached from it only through
    /// connectors (so its inputs are inputs of the whole model)?
    fn is_top_level_interface(&self, mut inst: InstanceId) -> bool {
        loop {
            let i = &self.instances[inst];
            match i.parent {
                None => return i.kind == InstKind::Model,
                Some(p) => {
                    if !matches!(i.kind, InstKind::Connector | InstKind::Record) {
                        return false;
                    }
                    inst = p;
                }
            }
        }
    }
}

/// Facts about one component declaration shared by its array elements.
pub(crate) struct CompInfo {
    pub name: String,
    pub path: String,
    pub variability: Variability,
    pub causality: Causality,
    pub flow: bool,
    pub connector: bool,
    pub protected: bool,
    pub description: Option<String>,
    pub span: Span,
    pub decl_span: Span,
    pub enumeration: Option<Arc<[String]>>,
}

pub(crate) fn unsupported(what: &str, span: Span) -> Diagnostic {
    Diagnostic::new(Code::Unsupported, format!("not supported yet: {what}")).at(span)
}

pub(crate) fn child_path(parent: &str, name: &str) -> String {
    if parent.is_empty() {
        name.to_string()
    } else {
        format!("{parent}.{name}")
    }
}

/// `[1,2]` for an index tuple ("" for a scalar).
pub(crate) fn index_suffix(idx: &[usize]) -> String {
    if idx.is_empty() {
        String::new()
    } else {
        format!(
            "[{}]",
            idx.iter()
                .map(|i| i.to_string())
                .collect::<Vec<_>>()
                .join(",")
        )
    }
}

/// All index tuples of an array of the given sizes, in row-major order (one empty tuple
/// for a scalar).
pub(crate) fn indices(dims: &[usize]) -> Vec<Vec<usize>> {
    let mut out = vec![Vec::new()];
    for &d in dims {
        let mut next = Vec::with_capacity(out.len() * d);
        for prefix in &out {
            for i in 1..=d {
                let mut p = prefix.clone();
                p.push(i);
                next.push(p);
            }
        }
        out = next;
    }
    out
}

/// A `final` element cannot be redeclared (spec 7.3.3).
fn final_redeclared(original: &ast::Ident, at: Span) -> Diagnostic {
    Diagnostic::new(
        Code::InvalidUse,
        format!("`{}` is final and cannot be redeclared", original.name),
    )
    .at(at)
    .also(original.span, "declared final here")
    .with_help(format!(
        "remove `final` from the declaration of `{}`, or do not redeclare it (spec 7.3.3)",
        original.name
    ))
}

/// A redeclaration keeps the visibility of the element it replaces (spec 7.3.3).
fn visibility_changed(name: &ast::Ident, was_protected: bool, original: Span) -> Diagnostic {
    let (was, now) = if was_protected {
        ("protected", "public")
    } else {
        ("public", "protected")
    };
    Diagnostic::new(
        Code::InvalidUse,
        format!("`{}` is {was} but redeclared as {now}", name.name),
    )
    .at(name.span)
    .also(original, format!("declared {was} here"))
    .with_help(format!(
        "write the redeclaration in a {was} section, as the original declaration (spec 7.3.3)"
    ))
}

/// Only an element declared `replaceable` may be redeclared (spec 7.3).
fn check_replaceable(original: &ast::Component, at: Span) -> Result<(), Diagnostic> {
    if original.prefixes.final_ {
        return Err(final_redeclared(&original.name, at));
    }
    if original.prefixes.replaceable && original.type_prefixes.variability == Variability::Constant
    {
        return Err(Diagnostic::new(
            Code::InvalidUse,
            format!(
                "`{}` is a constant and cannot be redeclared",
                original.name.name
            ),
        )
        .at(at)
        .also(original.name.span, "declared constant here")
        .with_help("give the constant its value with a modifier instead, or declare it a replaceable parameter (spec 7.3.3)"));
    }
    if original.prefixes.replaceable {
        return Ok(());
    }
    Err(Diagnostic::new(
        Code::InvalidUse,
        format!(
            "`{}` is not replaceable and cannot be redeclared",
            original.name.name
        ),
    )
    .at(at)
    .also(original.name.span, "declared here without `replaceable`")
    .with_help(format!(
        "declare it `replaceable {} {} ...`",
        original.type_spec.name.dotted(),
        original.name.name
    )))
}

fn name_parts(name: &ast::Name) -> Vec<String> {
    name.parts.iter().map(|p| p.name.clone()).collect()
}

/// `.A.B.C` as a global name (every part at `span`).
fn global_name(full: &str, span: Span) -> ast::Name {
    ast::Name {
        global: true,
        parts: full
            .split('.')
            .map(|p| ast::Ident {
                name: p.to_string(),
                span,
            })
            .collect(),
        span,
    }
}

fn builtin_type(name: &ast::Name) -> Option<ScalarType> {
    if name.parts.len() != 1 {
        return None;
    }
    match name.parts[0].name.as_str() {
        "Real" => Some(ScalarType::Real),
        "Integer" => Some(ScalarType::Integer),
        "Boolean" => Some(ScalarType::Boolean),
        "String" => Some(ScalarType::String),
        _ => None,
    }
}

fn max_variability(a: Variability, b: Variability) -> Variability {
    fn rank(v: Variability) -> u8 {
        match v {
            Variability::Continuous => 0,
            Variability::Discrete => 1,
            Variability::Parameter => 2,
            Variability::Constant => 3,
        }
    }
    if rank(a) >= rank(b) {
        a
    } else {
        b
    }
}

pub(crate) fn compatible(var: ScalarType, value: ScalarType) -> bool {
    use ScalarType::*;
    matches!(
        (var, value),
        (Real, Real | Integer) | (Integer, Integer) | (Boolean, Boolean) | (String, String)
    )
}

fn article(t: ScalarType) -> String {
    match t {
        ScalarType::Integer => "an Integer".into(),
        t => format!("a {}", t.keyword()),
    }
}

/// Convert a value to a variable's type (Integer → Real), or say why not.
fn coerce(ty: ScalarType, v: Value) -> Result<Value, String> {
    match (ty, v) {
        (ScalarType::Real, Value::Integer(i)) => Ok(Value::Real(i as f64)),
        (ScalarType::Real, v @ Value::Real(_)) => Ok(v),
        (ScalarType::Integer, v @ Value::Integer(_)) => Ok(v),
        (ScalarType::Boolean, v @ Value::Bool(_)) => Ok(v),
        (ScalarType::String, v @ Value::String(_)) => Ok(v),
        (ty, v) => Err(format!(
            "a {} parameter cannot take the value {v}",
            ty.keyword()
        )),
    }
}

/// Read `annotation(experiment(...))` of the model class.
fn experiment(def: &ast::ClassDef) -> flat::Experiment {
    let mut ex = flat::Experiment::default();
    let Some(ann) = def.annotation() else {
        return ex;
    };
    for a in &ann.arguments {
        let ast::Argument::Modify {
            name,
            modification: Some(m),
            ..
        } = a
        else {
            continue;
        };
        if name.dotted() != "experiment" {
            continue;
        }
        for inner in m.arguments.iter().flatten() {
            let ast::Argument::Modify {
                name,
                modification: Some(m),
                ..
            } = inner
            else {
                continue;
            };
            let Some(value) = m.binding.as_ref().and_then(literal_number) else {
                continue;
            };
            match name.dotted().as_str() {
                "StartTime" => ex.start_time = Some(value),
                "StopTime" => ex.stop_time = Some(value),
                "Interval" => ex.interval = Some(value),
                "Tolerance" => ex.tolerance = Some(value),
                _ => {}
            }
        }
    }
    ex
}

fn literal_number(e: &ast::Expr) -> Option<f64> {
    match &e.kind {
        ast::ExprKind::Real(x) => Some(*x),
        ast::ExprKind::Integer(i) => Some(*i as f64),
        ast::ExprKind::Unary {
            op: ast::UnOp::Neg,
            operand,
        } => literal_number(operand).map(|x| -x),
        _ => None,
    }
}

/// Renumber variable references after hidden variables were dropped.
fn remap_model(m: &mut FlatModel, map: &[usize]) {
    for v in &mut m.variables {
        for e in [
            &mut v.binding,
            &mut v.start,
            &mut v.min,
            &mut v.max,
            &mut v.nominal,
        ]
        .into_iter()
        .flatten()
        {
            remap_expr(e, map);
        }
    }
    for eq in m.equations.iter_mut().chain(m.initial_equations.iter_mut()) {
        remap_equation(eq, map);
    }
    for a in m
        .algorithms
        .iter_mut()
        .chain(m.initial_algorithms.iter_mut())
    {
        for s in &mut a.statements {
            remap_statement(s, map);
        }
        for o in &mut a.outputs {
            *o = map.get(*o).copied().unwrap_or(*o);
        }
    }
}

pub(crate) fn remap_expr(e: &mut Expr, map: &[usize]) {
    match e {
        Expr::Var(v) => *v = map.get(*v).copied().unwrap_or(*v),
        Expr::Unary(_, a) => remap_expr(a, map),
        Expr::Binary(_, a, b) => {
            remap_expr(a, map);
            remap_expr(b, map);
        }
        Expr::If(br, o) => {
            for (c, x) in br {
                remap_expr(c, map);
                remap_expr(x, map);
            }
            remap_expr(o, map);
        }
        Expr::Builtin(_, args) | Expr::Call { args, .. } => {
            args.iter_mut().for_each(|a| remap_expr(a, map))
        }
        _ => {}
    }
}

fn remap_equation(eq: &mut flat::Equation, map: &[usize]) {
    match eq {
        flat::Equation::Equal { lhs, rhs, .. } => {
            remap_expr(lhs, map);
            remap_expr(rhs, map);
        }
        flat::Equation::Assert {
            condition, message, ..
        } => {
            remap_expr(condition, map);
            remap_expr(message, map);
        }
        flat::Equation::When { branches, .. } => {
            for (c, acts) in branches {
                remap_expr(c, map);
                for a in acts {
                    match a {
                        flat::WhenAction::Assign { var, value, .. }
                        | flat::WhenAction::Reinit { var, value, .. } => {
                            *var = map.get(*var).copied().unwrap_or(*var);
                            remap_expr(value, map);
                        }
                        flat::WhenAction::Assert {
                            condition, message, ..
                        } => {
                            remap_expr(condition, map);
                            remap_expr(message, map);
                        }
                        flat::WhenAction::Terminate { message, .. } => remap_expr(message, map),
                    }
                }
            }
        }
    }
}

pub(crate) fn remap_statement(s: &mut flat::Statement, map: &[usize]) {
    use flat::Statement as S;
    match s {
        S::Assign { var, value, .. } | S::Reinit { var, value, .. } => {
            *var = map.get(*var).copied().unwrap_or(*var);
            remap_expr(value, map);
        }
        S::If {
            branches,
            otherwise,
        } => {
            for (c, b) in branches {
                remap_expr(c, map);
                b.iter_mut().for_each(|x| remap_statement(x, map));
            }
            otherwise.iter_mut().for_each(|x| remap_statement(x, map));
        }
        S::While { condition, body } => {
            remap_expr(condition, map);
            body.iter_mut().for_each(|x| remap_statement(x, map));
        }
        S::When { branches } => {
            for (c, b) in branches {
                remap_expr(c, map);
                b.iter_mut().for_each(|x| remap_statement(x, map));
            }
        }
        S::Assert {
            condition, message, ..
        } => {
            remap_expr(condition, map);
            remap_expr(message, map);
        }
        S::Terminate { message, .. } => remap_expr(message, map),
        S::Break | S::Return => {}
    }
}

/// Does `e` call a user function (so that evaluating it needs the interpreter)?
fn calls_user_function(e: &Expr) -> bool {
    match e {
        Expr::Call { name, args, .. } => name != "String" || args.iter().any(calls_user_function),
        Expr::Unary(_, a) => calls_user_function(a),
        Expr::Binary(_, a, b) => calls_user_function(a) || calls_user_function(b),
        Expr::If(branches, other) => {
            branches
                .iter()
                .any(|(c, v)| calls_user_function(c) || calls_user_function(v))
                || calls_user_function(other)
        }
        Expr::Builtin(_, args) => args.iter().any(calls_user_function),
        _ => false,
    }
}
