//! Stored definitions, classes, elements, modifications, annotations.

use pest::iterators::Pair;

use super::{Build, Builder};
use crate::ast::{
    Annotation, Argument, Causality, ClassBody, ClassDef, ClassKind, Component, Constraining,
    Element, ElementPrefixes, Enumeration, Extends, External, Ident, Import, ImportKind, LongClass,
    Modification, Section, ShortClass, StoredDefinition, TypePrefixes, TypeSpec, Variability,
};
use crate::diagnostics::{Code, Diagnostic};
use crate::syntax::grammar::Rule;

type P<'i> = Pair<'i, Rule>;

/// Description string and annotation of a `comment`.
type Comment = (Option<String>, Option<Annotation>);

/// What is known about a class before its specifier is built.
#[derive(Clone, Copy)]
struct Header {
    kind: ClassKind,
    partial: bool,
    encapsulated: bool,
    prefixes: ElementPrefixes,
    span: crate::diagnostics::Span,
}

impl Header {
    fn into_class(self, name: Ident, body: ClassBody) -> Box<ClassDef> {
        Box::new(ClassDef {
            name,
            kind: self.kind,
            partial: self.partial,
            encapsulated: self.encapsulated,
            prefixes: self.prefixes,
            body,
            span: self.span,
        })
    }
}

impl Builder {
    /// The whole file.
    pub(crate) fn stored_definition(&mut self, p: P<'_>) -> Build<StoredDefinition> {
        let span = self.span(&p);
        let mut within = None;
        let mut classes = Vec::new();
        for c in p.into_inner() {
            match c.as_rule() {
                Rule::within_clause => within = Some(self.within(c)?),
                Rule::top_class => {
                    let final_ = self.has(&c, Rule::kw_final);
                    let def = self
                        .find(&c, Rule::class_definition)
                        .ok_or_else(|| self.missing(&c, "a class"))?;
                    let prefixes = ElementPrefixes {
                        final_,
                        ..ElementPrefixes::default()
                    };
                    classes.push(*self.class_definition(def, prefixes)?);
                }
                Rule::EOI => {}
                _ => return Err(self.internal(&c)),
            }
        }
        Ok(StoredDefinition {
            within,
            classes,
            span,
        })
    }

    /// `within A.B;` or a bare `within;` (empty name).
    fn within(&mut self, p: P<'_>) -> Build<crate::ast::Name> {
        match self.find(&p, Rule::name) {
            Some(n) => self.name(n),
            None => Ok(crate::ast::Name {
                global: false,
                parts: Vec::new(),
                span: self.span(&p),
            }),
        }
    }

    /// A class definition. Boxed: class definitions nest, and a `ClassDef` is large.
    fn class_definition(&mut self, p: P<'_>, prefixes: ElementPrefixes) -> Build<Box<ClassDef>> {
        let Some(class_prefixes) = self.find(&p, Rule::class_prefixes) else {
            return Err(self.missing(&p, "a class kind"));
        };
        let (partial, kind) = self.class_prefixes(class_prefixes)?;
        let header = Header {
            kind,
            partial,
            encapsulated: self.has(&p, Rule::kw_encapsulated),
            prefixes,
            span: self.span(&p),
        };
        let Some(spec) = self.find(&p, Rule::class_specifier) else {
            return Err(self.missing(&p, "a class specifier"));
        };
        let spec = self.first(&spec)?;
        match spec.as_rule() {
            Rule::long_class_specifier | Rule::extends_class_specifier => {
                self.long_class(spec, header)
            }
            Rule::short_class_specifier => self.short_class_specifier(spec, header),
            _ => Err(self.internal(&spec)),
        }
    }

    /// `[partial] kind` → (partial, kind).
    fn class_prefixes(&mut self, p: P<'_>) -> Build<(bool, ClassKind)> {
        let partial = self.has(&p, Rule::kw_partial);
        let kind = self
            .find(&p, Rule::class_kind)
            .ok_or_else(|| self.missing(&p, "a class kind"))?;
        let words: Vec<Rule> = kind.clone().into_inner().map(|c| c.as_rule()).collect();
        let has = |r: Rule| words.contains(&r);
        let kind = if has(Rule::kw_function) {
            if has(Rule::kw_operator) {
                ClassKind::OperatorFunction
            } else {
                ClassKind::Function
            }
        } else if has(Rule::kw_record) {
            if has(Rule::kw_operator) {
                ClassKind::OperatorRecord
            } else {
                ClassKind::Record
            }
        } else if has(Rule::kw_connector) {
            if has(Rule::kw_expandable) {
                ClassKind::ExpandableConnector
            } else {
                ClassKind::Connector
            }
        } else {
            match words.first() {
                Some(Rule::kw_class) => ClassKind::Class,
                Some(Rule::kw_model) => ClassKind::Model,
                Some(Rule::kw_block) => ClassKind::Block,
                Some(Rule::kw_type) => ClassKind::Type,
                Some(Rule::kw_package) => ClassKind::Package,
                Some(Rule::kw_operator) => ClassKind::Operator,
                _ => return Err(self.internal(&kind)),
            }
        };
        Ok((partial, kind))
    }

    /// `Name "doc" composition end Name` or `extends Name(mods) "doc" ... end Name`.
    fn long_class(&mut self, p: P<'_>, header: Header) -> Build<Box<ClassDef>> {
        let mut names = Vec::new();
        let mut description = None;
        let mut extends_mod = None;
        let mut composition = None;
        let is_extends = p.as_rule() == Rule::extends_class_specifier;
        for c in p.clone().into_inner() {
            match c.as_rule() {
                Rule::IDENT => names.push(self.ident(&c)),
                Rule::string_comment => description = self.string_comment(c),
                Rule::class_modification => extends_mod = Some(self.class_modification(c)?),
                Rule::composition => composition = Some(c),
                Rule::kw_extends | Rule::kw_end => {}
                _ => return Err(self.internal(&c)),
            }
        }
        let end_name = names.pop().ok_or_else(|| self.missing(&p, "an end name"))?;
        let name = names.pop().ok_or_else(|| self.missing(&p, "a name"))?;
        self.check_end_name(&name, &end_name);
        let composition = composition.ok_or_else(|| self.missing(&p, "a body"))?;
        let (sections, annotation) = self.composition(composition)?;
        let extends_base = is_extends.then(|| (name.clone(), extends_mod));
        let body = ClassBody::Long(LongClass {
            description,
            extends_base,
            sections,
            annotation,
            end_name,
        });
        Ok(header.into_class(name, body))
    }

    #[inline(never)]
    fn check_end_name(&mut self, name: &Ident, end_name: &Ident) {
        if name.name == end_name.name {
            return;
        }
        self.diags.push(
            Diagnostic::new(
                Code::EndNameMismatch,
                format!(
                    "`end {}` does not match the class name `{}`",
                    end_name.name, name.name
                ),
            )
            .at(end_name.span)
            .label(format!("expected `end {};`", name.name))
            .also(name.span, format!("class `{}` begins here", name.name))
            .with_help(format!("write `end {};`", name.name)),
        );
    }

    /// Sections in source order and the class annotation.
    fn composition(&mut self, p: P<'_>) -> Build<(Vec<Section>, Option<Annotation>)> {
        let mut sections = Vec::new();
        let mut annotation = None;
        for c in p.into_inner() {
            match c.as_rule() {
                Rule::element_list => {
                    let elements = self.element_list(c)?;
                    if !elements.is_empty() {
                        sections.push(Section::Elements {
                            protected: false,
                            elements,
                        });
                    }
                }
                Rule::section => self.section(c, &mut sections)?,
                Rule::external_clause => {
                    sections.push(Section::External(Box::new(self.external_clause(c)?)))
                }
                Rule::class_annotation => {
                    let a = self
                        .find(&c, Rule::annotation)
                        .ok_or_else(|| self.missing(&c, "an annotation"))?;
                    annotation = Some(self.annotation(a)?);
                }
                _ => return Err(self.internal(&c)),
            }
        }
        Ok((sections, annotation))
    }

    /// A `public`/`protected` element list or an equation/algorithm section.
    fn section(&mut self, p: P<'_>, out: &mut Vec<Section>) -> Build<()> {
        let c = self.first(&p)?;
        let section = match c.as_rule() {
            Rule::public_section | Rule::protected_section => {
                let protected = c.as_rule() == Rule::protected_section;
                let Some(list) = self.find(&c, Rule::element_list) else {
                    return Err(self.missing(&c, "elements"));
                };
                Section::Elements {
                    protected,
                    elements: self.element_list(list)?,
                }
            }
            Rule::equation_section => self.equation_section(c)?,
            Rule::algorithm_section => self.algorithm_section(c)?,
            _ => return Err(self.internal(&c)),
        };
        out.push(section);
        Ok(())
    }

    /// Short class specifiers: `T = [input|output] Base[dims](mods) "doc"`,
    /// `E = enumeration(...)` and the unsupported `D = der(F, x)`.
    fn short_class_specifier(&mut self, p: P<'_>, header: Header) -> Build<Box<ClassDef>> {
        let mut it = p.clone().into_inner();
        let name = self.expect(&mut it, &p, Rule::IDENT)?;
        let name = self.ident(&name);
        let _eq = self.expect(&mut it, &p, Rule::EQUALS)?;
        let body = it.next().ok_or_else(|| self.missing(&p, "a body"))?;
        let body = match body.as_rule() {
            Rule::short_body => ClassBody::Short(self.short_body(body)?),
            Rule::enumeration_body => self.enumeration(body)?,
            Rule::der_class_body => {
                self.unsupported(&body, "a `der(...)` class specifier");
                ClassBody::Unsupported(body.as_str().to_string())
            }
            _ => return Err(self.internal(&body)),
        };
        Ok(header.into_class(name, body))
    }

    fn short_body(&mut self, p: P<'_>) -> Build<ShortClass> {
        let mut causality = Causality::None;
        let mut base = None;
        let mut dims = Vec::new();
        let mut modification = None;
        let mut comment = (None, None);
        let mut base_span = None;
        for c in p.clone().into_inner() {
            match c.as_rule() {
                Rule::base_prefix => causality = self.causality(&c),
                Rule::type_specifier => {
                    base_span = Some(self.span(&c));
                    base = Some(self.name(c)?);
                }
                Rule::array_subscripts => {
                    base_span = base_span.map(|s| s.to(self.span(&c)));
                    self.array_subscripts(c, &mut dims)?;
                }
                Rule::class_modification => modification = Some(self.class_modification(c)?),
                Rule::comment => comment = self.comment(c)?,
                _ => return Err(self.internal(&c)),
            }
        }
        let name = base.ok_or_else(|| self.missing(&p, "a base type"))?;
        let span = base_span.unwrap_or(name.span);
        Ok(ShortClass {
            causality,
            base: TypeSpec { name, dims, span },
            modification,
            description: comment.0,
            annotation: comment.1,
        })
    }

    fn causality(&self, p: &P<'_>) -> Causality {
        if self.has(p, Rule::kw_input) {
            Causality::Input
        } else if self.has(p, Rule::kw_output) {
            Causality::Output
        } else {
            Causality::None
        }
    }

    /// `enumeration(a "doc", b)`; `enumeration(:)` is kept as unsupported.
    fn enumeration(&mut self, p: P<'_>) -> Build<ClassBody> {
        if self.has(&p, Rule::COLON) {
            self.unsupported(&p, "an unspecified enumeration `enumeration(:)`");
            return Ok(ClassBody::Unsupported(p.as_str().to_string()));
        }
        let mut literals = Vec::new();
        let mut comment = (None, None);
        for c in p.clone().into_inner() {
            match c.as_rule() {
                Rule::enum_list => {
                    for lit in c.into_inner().filter(|l| l.as_rule() == Rule::enum_literal) {
                        let mut it = lit.clone().into_inner();
                        let name = self.expect(&mut it, &lit, Rule::IDENT)?;
                        let name = self.ident(&name);
                        let doc = match it.next() {
                            Some(cm) => self.comment(cm)?.0,
                            None => None,
                        };
                        literals.push((name, doc));
                    }
                }
                Rule::comment => comment = self.comment(c)?,
                Rule::kw_enumeration | Rule::LPAREN | Rule::RPAREN => {}
                _ => return Err(self.internal(&c)),
            }
        }
        Ok(ClassBody::Enumeration(Enumeration {
            literals,
            description: comment.0,
            annotation: comment.1,
        }))
    }

    fn element_list(&mut self, p: P<'_>) -> Build<Vec<Element>> {
        let mut out = Vec::new();
        for c in p.into_inner() {
            match c.as_rule() {
                Rule::element => self.element(c, &mut out)?,
                Rule::SEMI => {}
                _ => return Err(self.internal(&c)),
            }
        }
        Ok(out)
    }

    /// One element; a component clause with several names adds several components.
    fn element(&mut self, p: P<'_>, out: &mut Vec<Element>) -> Build<()> {
        let c = self.first(&p)?;
        match c.as_rule() {
            Rule::import_clause => self.import(c, out),
            Rule::extends_clause => self.extends(c, out),
            Rule::element_decl => self.element_decl(c, out),
            _ => Err(self.internal(&c)),
        }
    }

    fn element_decl(&mut self, p: P<'_>, out: &mut Vec<Element>) -> Build<()> {
        let mut prefixes = ElementPrefixes::default();
        for c in p.clone().into_inner() {
            match c.as_rule() {
                Rule::element_prefix => {
                    let kw = c.clone().into_inner().next().map(|k| k.as_rule());
                    match kw {
                        Some(Rule::kw_redeclare) => prefixes.redeclare = true,
                        Some(Rule::kw_final) => prefixes.final_ = true,
                        Some(Rule::kw_inner) => prefixes.inner = true,
                        Some(Rule::kw_outer) => prefixes.outer = true,
                        _ => return Err(self.internal(&c)),
                    }
                }
                Rule::replaceable_element => {
                    prefixes.replaceable = true;
                    return self.replaceable(c, &p, prefixes, out);
                }
                Rule::class_definition => {
                    let def = self.class_definition(c, prefixes)?;
                    out.push(Element::Class(def));
                }
                Rule::component_clause => self.component_clause(c, &p, prefixes, out)?,
                _ => return Err(self.internal(&c)),
            }
        }
        Ok(())
    }

    /// `replaceable <class or component> [constrainedby T(...) "doc"]`. The constraining
    /// clause is not kept; its description is given to components that have none.
    fn replaceable(
        &mut self,
        p: P<'_>,
        element: &P<'_>,
        prefixes: ElementPrefixes,
        out: &mut Vec<Element>,
    ) -> Build<()> {
        let first = out.len();
        let mut comment = (None, None);
        let mut constraining = None;
        for c in p.into_inner() {
            match c.as_rule() {
                Rule::class_definition => {
                    let def = self.class_definition(c, prefixes)?;
                    out.push(Element::Class(def));
                }
                Rule::component_clause => self.component_clause(c, element, prefixes, out)?,
                Rule::comment => comment = self.comment(c)?,
                Rule::constraining_clause => constraining = Some(self.constraining(c)?),
                Rule::kw_replaceable => {}
                _ => return Err(self.internal(&c)),
            }
        }
        for e in &mut out[first..] {
            if let Element::Component(comp) = e {
                comp.constrainedby.clone_from(&constraining);
                if comp.description.is_none() {
                    comp.description.clone_from(&comment.0);
                }
                if comp.annotation.is_none() {
                    comp.annotation.clone_from(&comment.1);
                }
            }
        }
        Ok(())
    }

    fn import(&mut self, p: P<'_>, out: &mut Vec<Element>) -> Build<()> {
        let span = self.span(&p);
        let mut kind = None;
        let mut description = None;
        for c in p.clone().into_inner() {
            match c.as_rule() {
                Rule::import_rename => {
                    let mut it = c.clone().into_inner();
                    let alias = self.expect(&mut it, &c, Rule::IDENT)?;
                    let alias = self.ident(&alias);
                    let _eq = self.expect(&mut it, &c, Rule::EQUALS)?;
                    let name = self.expect(&mut it, &c, Rule::name)?;
                    kind = Some(ImportKind::Renaming(alias, self.name(name)?));
                }
                Rule::import_body => kind = Some(self.import_body(c)?),
                Rule::comment => description = self.comment(c)?.0,
                Rule::kw_import => {}
                _ => return Err(self.internal(&c)),
            }
        }
        let kind = kind.ok_or_else(|| self.missing(&p, "a name"))?;
        out.push(Element::Import(Import {
            kind,
            description,
            span,
        }));
        Ok(())
    }

    /// `A.B.C`, `A.B.*` or `A.B.{C, D}`.
    fn import_body(&mut self, p: P<'_>) -> Build<ImportKind> {
        let mut it = p.clone().into_inner();
        let name = self.expect(&mut it, &p, Rule::name)?;
        let name = self.name(name)?;
        if self.has(&p, Rule::import_all) {
            return Ok(ImportKind::Unqualified(name));
        }
        match self.find(&p, Rule::import_list) {
            Some(list) => {
                let idents = list
                    .into_inner()
                    .filter(|c| c.as_rule() == Rule::IDENT)
                    .map(|c| self.ident(&c))
                    .collect();
                Ok(ImportKind::Multiple(name, idents))
            }
            None => Ok(ImportKind::Qualified(name)),
        }
    }

    fn extends(&mut self, p: P<'_>, out: &mut Vec<Element>) -> Build<()> {
        let span = self.span(&p);
        let mut base = None;
        let mut modification = None;
        let mut annotation = None;
        for c in p.clone().into_inner() {
            match c.as_rule() {
                Rule::type_specifier => base = Some(self.name(c)?),
                Rule::class_modification => modification = Some(self.class_modification(c)?),
                Rule::annotation => annotation = Some(self.annotation(c)?),
                Rule::kw_extends => {}
                _ => return Err(self.internal(&c)),
            }
        }
        let base = base.ok_or_else(|| self.missing(&p, "a base class"))?;
        out.push(Element::Extends(Extends {
            base,
            modification,
            annotation,
            span,
        }));
        Ok(())
    }

    /// `prefixes Type[dims] a(...) = e "doc", b ...`. A single declaration's span covers
    /// the whole element; with several, each covers its own declaration.
    fn component_clause(
        &mut self,
        p: P<'_>,
        element: &P<'_>,
        prefixes: ElementPrefixes,
        out: &mut Vec<Element>,
    ) -> Build<()> {
        let mut type_prefixes = TypePrefixes::default();
        let mut type_spec = None;
        let mut declarations = Vec::new();
        for c in p.clone().into_inner() {
            match c.as_rule() {
                Rule::type_prefix => type_prefixes = self.type_prefix(&c),
                Rule::type_specifier => {
                    let span = self.span(&c);
                    let name = self.name(c)?;
                    type_spec = Some(TypeSpec {
                        name,
                        dims: Vec::new(),
                        span,
                    });
                }
                Rule::array_subscripts => {
                    let span = self.span(&c);
                    if let Some(t) = type_spec.as_mut() {
                        t.span = t.span.to(span);
                        self.array_subscripts(c, &mut t.dims)?;
                    }
                }
                Rule::component_list => {
                    declarations.extend(
                        c.into_inner()
                            .filter(|d| d.as_rule() == Rule::component_declaration),
                    );
                }
                _ => return Err(self.internal(&c)),
            }
        }
        let type_spec = type_spec.ok_or_else(|| self.missing(&p, "a type"))?;
        let whole = (declarations.len() == 1).then(|| self.span(element));
        for d in declarations {
            let mut comp = self.component_declaration(d, prefixes, type_prefixes, &type_spec)?;
            if let Some(span) = whole {
                comp.span = span;
            }
            out.push(Element::Component(comp));
        }
        Ok(())
    }

    fn type_prefix(&self, p: &P<'_>) -> TypePrefixes {
        let mut t = TypePrefixes::default();
        for c in p.clone().into_inner() {
            match c.as_rule() {
                Rule::kw_flow => t.flow = true,
                Rule::kw_stream => t.stream = true,
                Rule::kw_discrete => t.variability = Variability::Discrete,
                Rule::kw_parameter => t.variability = Variability::Parameter,
                Rule::kw_constant => t.variability = Variability::Constant,
                Rule::kw_input => t.causality = Causality::Input,
                Rule::kw_output => t.causality = Causality::Output,
                _ => {}
            }
        }
        t
    }

    fn component_declaration(
        &mut self,
        p: P<'_>,
        prefixes: ElementPrefixes,
        type_prefixes: TypePrefixes,
        type_spec: &TypeSpec,
    ) -> Build<Component> {
        let span = self.span(&p);
        let mut decl = None;
        let mut condition = None;
        let mut comment = (None, None);
        for c in p.clone().into_inner() {
            match c.as_rule() {
                Rule::declaration => decl = Some(c),
                Rule::condition_attribute => {
                    let e = self
                        .find(&c, Rule::expression)
                        .ok_or_else(|| self.missing(&c, "a condition"))?;
                    condition = Some(self.expression(e)?);
                }
                Rule::comment => comment = self.comment(c)?,
                _ => return Err(self.internal(&c)),
            }
        }
        let decl = decl.ok_or_else(|| self.missing(&p, "a declaration"))?;
        let (name, dims, modification) = self.declaration(decl)?;
        Ok(Component {
            constrainedby: None,
            prefixes,
            type_prefixes,
            type_spec: type_spec.clone(),
            name,
            dims,
            modification,
            condition,
            description: comment.0,
            annotation: comment.1,
            span,
        })
    }

    /// `name[dims] modification`.
    fn declaration(
        &mut self,
        p: P<'_>,
    ) -> Build<(Ident, Vec<crate::ast::Subscript>, Option<Modification>)> {
        let mut name = None;
        let mut dims = Vec::new();
        let mut modification = None;
        for c in p.clone().into_inner() {
            match c.as_rule() {
                Rule::IDENT => name = Some(self.ident(&c)),
                Rule::array_subscripts => self.array_subscripts(c, &mut dims)?,
                Rule::modification => modification = Some(self.modification(c)?),
                _ => return Err(self.internal(&c)),
            }
        }
        let name = name.ok_or_else(|| self.missing(&p, "a name"))?;
        Ok((name, dims, modification))
    }

    /// `(args) = e`, `(args)`, `= e` or `:= e`.
    fn modification(&mut self, p: P<'_>) -> Build<Modification> {
        let span = self.span(&p);
        let mut arguments = None;
        let mut binding = None;
        for c in p.into_inner() {
            match c.as_rule() {
                Rule::class_modification => arguments = Some(self.class_modification(c)?),
                Rule::modification_expression => {
                    let e = c.clone().into_inner().next();
                    match e {
                        Some(e) if e.as_rule() == Rule::expression => {
                            binding = Some(self.expression(e)?)
                        }
                        _ => self.unsupported(&c, "`break` as a modification value"),
                    }
                }
                Rule::EQUALS | Rule::ASSIGN => {}
                _ => return Err(self.internal(&c)),
            }
        }
        Ok(Modification {
            arguments,
            binding,
            span,
        })
    }

    /// `( argument, ... )`.
    pub(crate) fn class_modification(&mut self, p: P<'_>) -> Build<Vec<Argument>> {
        let mut args = Vec::new();
        let Some(list) = self.find(&p, Rule::argument_list) else {
            return Ok(args);
        };
        for c in list.into_inner().filter(|c| c.as_rule() == Rule::argument) {
            self.argument(c, &mut args)?;
        }
        Ok(args)
    }

    /// One modifier, pushed onto `out` (`break` modifiers are reported and skipped).
    fn argument(&mut self, p: P<'_>, out: &mut Vec<Argument>) -> Build<()> {
        let c = self.first(&p)?;
        let span = self.span(&c);
        match c.as_rule() {
            Rule::element_redeclaration => {
                let flags = (self.has(&c, Rule::kw_each), self.has(&c, Rule::kw_final));
                let element = self.redeclared_element(&c)?;
                out.push(Argument::Redeclare {
                    each: flags.0,
                    final_: flags.1,
                    element: Box::new(element),
                    span,
                });
            }
            Rule::inheritance_modification => {
                self.unsupported(&c, "`break` in an extends modification");
            }
            Rule::element_modification_or_replaceable => {
                if let Some(r) = self.find(&c, Rule::element_replaceable) {
                    let flags = (self.has(&c, Rule::kw_each), self.has(&c, Rule::kw_final));
                    let element = self.redeclared_element(&r)?;
                    out.push(Argument::Redeclare {
                        each: flags.0,
                        final_: flags.1,
                        element: Box::new(element),
                        span,
                    });
                    return Ok(());
                }
                let flags = (self.has(&c, Rule::kw_each), self.has(&c, Rule::kw_final));
                let Some(m) = self.find(&c, Rule::element_modification) else {
                    return Err(self.missing(&c, "a modification"));
                };
                self.element_modification(m, flags, span, out)?;
            }
            _ => return Err(self.internal(&c)),
        }
        Ok(())
    }

    /// `constrainedby T(mods)`.
    fn constraining(&mut self, p: P<'_>) -> Build<Box<Constraining>> {
        let t = self
            .find(&p, Rule::type_specifier)
            .ok_or_else(|| self.missing(&p, "a type"))?;
        let name = self.name(t)?;
        let modification = match self.find(&p, Rule::class_modification) {
            Some(m) => Some(self.class_modification(m)?),
            None => None,
        };
        Ok(Box::new(Constraining { name, modification }))
    }

    /// The element of `redeclare ...` / `replaceable ...` in a modification: a short class
    /// definition or a one-component clause (a constraining clause is not kept).
    fn redeclared_element(&mut self, p: &P<'_>) -> Build<Element> {
        let prefixes = ElementPrefixes {
            redeclare: self.has(p, Rule::kw_redeclare),
            final_: self.has(p, Rule::kw_final),
            replaceable: self.has(p, Rule::kw_replaceable),
            ..ElementPrefixes::default()
        };
        for c in p.clone().into_inner() {
            match c.as_rule() {
                Rule::element_replaceable => return self.redeclared_element(&c),
                Rule::short_class_definition => {
                    let cp = self
                        .find(&c, Rule::class_prefixes)
                        .ok_or_else(|| self.missing(&c, "a class kind"))?;
                    let (partial, kind) = self.class_prefixes(cp)?;
                    let header = Header {
                        kind,
                        partial,
                        encapsulated: false,
                        prefixes,
                        span: self.span(&c),
                    };
                    let spec = self
                        .find(&c, Rule::short_class_specifier)
                        .ok_or_else(|| self.missing(&c, "a class specifier"))?;
                    return Ok(Element::Class(self.short_class_specifier(spec, header)?));
                }
                Rule::component_clause1 => {
                    let type_prefixes = self
                        .find(&c, Rule::type_prefix)
                        .map(|t| self.type_prefix(&t))
                        .unwrap_or_default();
                    let t = self
                        .find(&c, Rule::type_specifier)
                        .ok_or_else(|| self.missing(&c, "a type"))?;
                    let type_spec = TypeSpec {
                        span: self.span(&t),
                        name: self.name(t)?,
                        dims: Vec::new(),
                    };
                    let d = self
                        .find(&c, Rule::component_declaration1)
                        .ok_or_else(|| self.missing(&c, "a declaration"))?;
                    let mut comp =
                        self.component_declaration(d, prefixes, type_prefixes, &type_spec)?;
                    comp.span = self.span(&c);
                    if let Some(cc) = self.find(p, Rule::constraining_clause) {
                        comp.constrainedby = Some(self.constraining(cc)?);
                    }
                    return Ok(Element::Component(comp));
                }
                _ => {}
            }
        }
        Err(self.missing(p, "a class or component to redeclare"))
    }

    /// `name(...) = e "doc"` with its `each` and `final` flags.
    fn element_modification(
        &mut self,
        p: P<'_>,
        (each, final_): (bool, bool),
        span: crate::diagnostics::Span,
        out: &mut Vec<Argument>,
    ) -> Build<()> {
        let mut name = None;
        let mut modification = None;
        let mut description = None;
        for c in p.clone().into_inner() {
            match c.as_rule() {
                Rule::name => name = Some(self.name(c)?),
                Rule::modification => modification = Some(self.modification(c)?),
                Rule::string_comment => description = self.string_comment(c),
                _ => return Err(self.internal(&c)),
            }
        }
        let Some(name) = name else {
            return Err(self.missing(&p, "a name"));
        };
        out.push(Argument::Modify {
            each,
            final_,
            name,
            modification,
            description,
            span,
        });
        Ok(())
    }

    /// `annotation(...)`.
    pub(crate) fn annotation(&mut self, p: P<'_>) -> Build<Annotation> {
        let span = self.span(&p);
        let m = self
            .find(&p, Rule::class_modification)
            .ok_or_else(|| self.missing(&p, "arguments"))?;
        Ok(Annotation {
            arguments: self.class_modification(m)?,
            span,
        })
    }

    /// `"doc" + "more" annotation(...)`.
    pub(crate) fn comment(&mut self, p: P<'_>) -> Build<Comment> {
        let mut description = None;
        let mut annotation = None;
        for c in p.into_inner() {
            match c.as_rule() {
                Rule::string_comment => description = self.string_comment(c),
                Rule::annotation => annotation = Some(self.annotation(c)?),
                _ => return Err(self.internal(&c)),
            }
        }
        Ok((description, annotation))
    }

    /// Concatenated description strings, `None` if there are none.
    fn string_comment(&mut self, p: P<'_>) -> Option<String> {
        let mut out: Option<String> = None;
        for c in p.into_inner().filter(|c| c.as_rule() == Rule::STRING) {
            let s = self.string(&c);
            out.get_or_insert_with(String::new).push_str(&s);
        }
        out
    }
}

impl Builder {
    /// `external "C" y = f(u, n) annotation(...);`
    fn external_clause(&mut self, p: P<'_>) -> Build<External> {
        let span = self.span(&p);
        let mut out = External {
            language: None,
            function: None,
            output: None,
            args: Vec::new(),
            span,
        };
        for c in p.into_inner() {
            match c.as_rule() {
                Rule::STRING => out.language = Some(self.string(&c)),
                Rule::external_function_call => {
                    for part in c.into_inner() {
                        match part.as_rule() {
                            Rule::component_reference => {
                                out.output = Some(self.component_reference(part)?)
                            }
                            Rule::IDENT => out.function = Some(self.ident(&part)),
                            Rule::expression_list => self.expression_list(part, &mut out.args)?,
                            _ => {}
                        }
                    }
                }
                _ => {}
            }
        }
        Ok(out)
    }
}
