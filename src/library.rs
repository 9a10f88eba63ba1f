//! Loading classes from files and MSL-style directory packages, and Modelica name lookup.
//!
//! Files are parsed lazily, the first time a class in them is needed, so a large library
//! on the path costs nothing until used (and a file oleo cannot parse only matters if a
//! model uses it). Classes live in an arena addressed by [`ClassId`]; lookup follows
//! Modelica's scoping (spec §5.3): local and inherited nested classes, imports, then the
//! enclosing classes, then the top-level roots. This module knows nothing of instances.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::rc::Rc;

use crate::ast::{ClassBody, ClassDef, Element, ImportKind, Name, StoredDefinition};
use crate::diagnostics::{Code, Diagnostic, FileId, SourceMap, Span};
use crate::syntax;

/// Index of a class in the [`Library`] arena.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ClassId(pub u32);

/// One class known to the library.
#[derive(Debug)]
pub struct ClassNode {
    pub name: String,
    /// Fully qualified name, e.g. `Pkg.Sub.Model`.
    pub full_name: String,
    pub parent: Option<ClassId>,
    pub def: Rc<ClassDef>,
    /// For a directory package: the folder holding its children.
    dir: Option<PathBuf>,
    /// Children already looked up (found or not).
    children: HashMap<String, Option<ClassId>>,
    /// The names of its nested classes (body and folder), listed once: "did you mean"
    /// suggestions list them at every failed lookup.
    child_names: Option<Rc<Vec<String>>>,
    /// Its resolved `extends` bases, once every base resolved without a guarded cycle.
    bases: Option<Rc<Vec<ClassId>>>,
    /// Declared in a protected section of its parent (spec 4.1: not accessible by dot
    /// notation from outside the parent).
    pub protected: bool,
}

/// A root of the search path: either a folder of packages or one package folder.
#[derive(Debug, Clone)]
enum Root {
    /// A folder whose `*.mo` files and `*/package.mo` subfolders are top-level classes.
    Folder(PathBuf),
}

/// The classes of one run: the user's files plus lazily loaded library packages.
#[derive(Debug, Default)]
pub struct Library {
    pub sources: SourceMap,
    classes: Vec<ClassNode>,
    /// Top-level classes already found (or known absent).
    top: HashMap<String, Option<ClassId>>,
    /// Top-level classes in load order (user files first).
    top_order: Vec<ClassId>,
    roots: Vec<Root>,
    /// Directory packages given directly: name → folder.
    package_dirs: Vec<(String, PathBuf)>,
    /// Diagnostics from lazily loaded files (parse errors in library files).
    pub load_errors: Vec<Diagnostic>,
    /// Classes whose `extends` bases are being resolved (innermost last): resolving a
    /// base name can need the inherited members of an enclosing class, whose bases lead
    /// back here (`model A extends B; model B extends C; end B; end A;` with `C` outside
    /// A). Such a re-entry sees no inherited members (spec 5.6.1: the lookup of a base
    /// name does not use the elements that extends clause brings), instead of recursing
    /// until the depth limit with a branching factor per level.
    resolving_bases: Vec<ClassId>,
    /// The lowest `resolving_bases` position a guarded re-entry hit while the current
    /// resolution ran: a result that depended on an outer class's unfinished bases is
    /// not cached.
    lowest_guard_hit: usize,
    /// Entries of each root folder, listed once (for "did you mean" suggestions).
    root_entries: Option<Rc<Vec<String>>>,
    /// The predefined classes, once parsed.
    prelude: Option<Vec<(String, ClassId)>>,
}

/// What a name resolved to in lexical lookup.
#[derive(Debug, Clone, PartialEq)]
pub enum Found {
    Class(ClassId),
    /// A component declared in a class (e.g. a package constant): the class that declares
    /// it and the component's name; `rest` are the parts still to resolve inside it.
    Component {
        owner: ClassId,
        name: String,
        rest: Vec<String>,
    },
    /// A literal of an enumeration type: `StateSelect.prefer`, `Init.SteadyState`. Its
    /// value is `index` (1-based, spec 4.9.5: `Integer(E.first) = 1`).
    EnumLiteral {
        class: ClassId,
        index: usize,
    },
}

/// Classes every model can use without a library (spec 4.9: the predefined enumeration
/// types). Looked up after the user's files and the library path, so a class of the same
/// name there wins.
const PRELUDE: &str = "\
type StateSelect = enumeration(never \"Do not use as state at all.\", \
  avoid \"Use as state, if it cannot be avoided (but only if variable appears differentiated and no other potential state with attribute default, prefer, or always can be selected).\", \
  default \"Use as state if appropriate, but only if variable appears differentiated.\", \
  prefer \"Prefer it as state over those having the default, avoid, or never attribute.\", \
  always \"Do use it as a state.\");
type AssertionLevel = enumeration(warning, error);
";

const MAX_LOOKUP_DEPTH: usize = 64;

impl Library {
    pub fn new() -> Library {
        Library::default()
    }

    /// Add a search-path entry. A folder with `package.mo` is itself one package (named
    /// after the folder, without a trailing version such as ` 4.0.0`); any other folder
    /// holds top-level classes as `Name.mo` files and `Name/package.mo` folders.
    pub fn add_path(&mut self, dir: &Path) {
        if dir.join("package.mo").is_file() {
            let base = dir
                .file_name()
                .map(|s| s.to_string_lossy().to_string())
                .unwrap_or_default();
            let name = base.split(' ').next().unwrap_or(&base).to_string();
            self.package_dirs.push((name, dir.to_path_buf()));
        } else {
            self.roots.push(Root::Folder(dir.to_path_buf()));
        }
        self.root_entries = None;
    }

    /// Load a user file; its classes become top-level (or children of their `within`
    /// package). A `package.mo` is loaded as its directory package. Returns the classes
    /// defined in it, in order.
    pub fn load_file(&mut self, path: &Path) -> Result<Vec<ClassId>, Vec<Diagnostic>> {
        if path.file_name().map(|n| n == "package.mo").unwrap_or(false) {
            if let Some(dir) = path.parent() {
                let dir = if dir.as_os_str().is_empty() {
                    Path::new(".")
                } else {
                    dir
                };
                let name = dir
                    .canonicalize()
                    .ok()
                    .and_then(|d| d.file_name().map(|s| s.to_string_lossy().to_string()))
                    .unwrap_or_default();
                let name = name.split(' ').next().unwrap_or("").to_string();
                // A sub-package (`within A.B;`): its library root is that many folders
                // up; load the root and look the package up by its full name.
                let within = within_of(path);
                if !within.is_empty() {
                    let mut root = dir.canonicalize().unwrap_or_else(|_| dir.to_path_buf());
                    for _ in 0..within.len() + 1 {
                        root = root.parent().map(Path::to_path_buf).unwrap_or(root);
                    }
                    self.roots.insert(0, Root::Folder(root));
                    self.root_entries = None;
                    let mut parts = within;
                    parts.push(name);
                    return match self.lookup_in(None, true, &parts, 0) {
                        Ok(Found::Class(id)) => Ok(vec![id]),
                        Ok(_) => Err(vec![Diagnostic::new(
                            Code::Library,
                            format!("`{}` is not a class", parts.join(".")),
                        )]),
                        Err(d) => {
                            let mut all = std::mem::take(&mut self.load_errors);
                            all.push(d);
                            Err(all)
                        }
                    };
                }
                self.package_dirs
                    .insert(0, (name.clone(), dir.to_path_buf()));
                return match self.top_level(&name) {
                    Some(id) => Ok(vec![id]),
                    None => Err(std::mem::take(&mut self.load_errors)),
                };
            }
        }
        let (file, sd) = self.parse_path(path, None)?;
        let within = sd.within.as_ref().map(|w| w.dotted()).unwrap_or_default();
        let mut ids = Vec::new();
        for def in sd.classes {
            let id = if within.is_empty() {
                let id = self.push_class(def, None, None);
                let name = self.classes[id.0 as usize].name.clone();
                if let Some(Some(prev)) = self.top.get(&name) {
                    let prev_span = self.get(*prev).def.name.span;
                    return Err(vec![Diagnostic::new(
                        Code::Duplicate,
                        format!("class `{name}` is defined twice"),
                    )
                    .at(self.get(id).def.name.span)
                    .also(prev_span, "first defined here")]);
                }
                self.top.insert(name, Some(id));
                self.top_order.push(id);
                id
            } else {
                let parent = self.resolve_within(&within, file, &sd.within)?;
                let id = self.push_class(def, Some(parent), None);
                let name = self.classes[id.0 as usize].name.clone();
                self.classes[parent.0 as usize]
                    .children
                    .insert(name, Some(id));
                id
            };
            ids.push(id);
        }
        Ok(ids)
    }

    fn resolve_within(
        &mut self,
        within: &str,
        _file: FileId,
        name: &Option<Name>,
    ) -> Result<ClassId, Vec<Diagnostic>> {
        let parts: Vec<&str> = within.split('.').collect();
        let mut cur = self.top_level(parts[0]);
        for p in &parts[1..] {
            cur = cur.and_then(|c| self.member_class(c, p, 0));
        }
        cur.ok_or_else(|| {
            let mut d = Diagnostic::new(
                Code::UnknownClass,
                format!("the package `{within}` named by `within` was not found"),
            )
            .with_help("add the folder holding that package with `--lib DIR` or OLEO_PATH");
            if let Some(n) = name {
                d = d.at(n.span);
            }
            vec![d]
        })
    }

    /// Parse a file from disk, registering its text in the source map.
    fn parse_path(
        &mut self,
        path: &Path,
        blame: Option<Span>,
    ) -> Result<(FileId, StoredDefinition), Vec<Diagnostic>> {
        let bytes = std::fs::read(path).map_err(|e| {
            let mut d = Diagnostic::new(Code::Io, format!("cannot read `{}`: {e}", path.display()));
            if let Some(s) = blame {
                d = d.at(s);
            }
            vec![d]
        })?;
        let text = match String::from_utf8(bytes) {
            Ok(t) => t,
            Err(e) => {
                let off = e.utf8_error().valid_up_to();
                let lossy = String::from_utf8_lossy(e.as_bytes()).to_string();
                let file = self.sources.add(path, lossy);
                return Err(vec![Diagnostic::new(
                    Code::NotText,
                    format!("`{}` is not UTF-8 text", path.display()),
                )
                .at(Span::new(file, off, off + 1))
                .label("invalid byte here")
                .with_help("save the file as UTF-8")]);
            }
        };
        let file = self.sources.add(path, text);
        let text = self
            .sources
            .get(file)
            .map(|f| f.text.clone())
            .unwrap_or_default();
        let (tree, errors) = syntax::parse(file, &text);
        match tree {
            Some(t) if errors.is_empty() => Ok((file, t)),
            _ => {
                let mut errors = errors;
                if errors.is_empty() {
                    errors.push(
                        Diagnostic::new(Code::Syntax, "the file could not be parsed")
                            .at(Span::new(file, 0, 0)),
                    );
                }
                Err(errors)
            }
        }
    }

    fn push_class(
        &mut self,
        def: ClassDef,
        parent: Option<ClassId>,
        dir: Option<PathBuf>,
    ) -> ClassId {
        let id = ClassId(self.classes.len() as u32);
        let name = def.name.name.clone();
        let full_name = match parent {
            Some(p) => format!("{}.{}", self.classes[p.0 as usize].full_name, name),
            None => name.clone(),
        };
        self.classes.push(ClassNode {
            name,
            full_name,
            parent,
            def: Rc::new(def),
            dir,
            children: HashMap::new(),
            child_names: None,
            bases: None,
            protected: false,
        });
        id
    }

    pub fn get(&self, id: ClassId) -> &ClassNode {
        &self.classes[id.0 as usize]
    }

    /// All top-level classes loaded so far, user files first.
    pub fn top_level_classes(&self) -> &[ClassId] {
        &self.top_order
    }

    /// Find a top-level class by name, loading it from the path if needed.
    pub fn top_level(&mut self, name: &str) -> Option<ClassId> {
        if let Some(found) = self.top.get(name) {
            return *found;
        }
        let found = self.load_top_level(name);
        self.top.insert(name.to_string(), found);
        if let Some(id) = found {
            self.top_order.push(id);
        }
        found
    }

    fn load_top_level(&mut self, name: &str) -> Option<ClassId> {
        let dirs: Vec<PathBuf> = self
            .package_dirs
            .iter()
            .filter(|(n, _)| n == name)
            .map(|(_, d)| d.clone())
            .collect();
        for dir in dirs {
            if let Some(id) = self.load_package_dir(&dir, name, None) {
                return Some(id);
            }
        }
        let roots = self.roots.clone();
        for Root::Folder(root) in roots {
            let pkg = root.join(name);
            if pkg.join("package.mo").is_file() {
                if let Some(id) = self.load_package_dir(&pkg, name, None) {
                    return Some(id);
                }
            }
            let file = root.join(format!("{name}.mo"));
            if file.is_file() {
                if let Some(id) = self.load_class_file(&file, name, None) {
                    return Some(id);
                }
            }
        }
        self.prelude_class(name)
    }

    /// A predefined class of [`PRELUDE`], parsed the first time one is needed.
    fn prelude_class(&mut self, name: &str) -> Option<ClassId> {
        if self.prelude.is_none() {
            let file = self.sources.add("<built-in>", PRELUDE);
            let (tree, _) = syntax::parse(file, PRELUDE);
            let mut ids = Vec::new();
            for def in tree.map(|t| t.classes).unwrap_or_default() {
                let n = def.name.name.clone();
                ids.push((n, self.push_class(def, None, None)));
            }
            self.prelude = Some(ids);
        }
        self.prelude
            .as_ref()?
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, id)| *id)
    }

    /// The literals of an enumeration type, following short definitions (`type E2 = E`);
    /// `None` when `id` is not an enumeration.
    pub fn enumeration_literals(&mut self, id: ClassId) -> Option<Vec<String>> {
        let mut cur = id;
        for _ in 0..MAX_LOOKUP_DEPTH {
            let def = self.classes[cur.0 as usize].def.clone();
            match &def.body {
                ClassBody::Enumeration(e) => {
                    return Some(e.literals.iter().map(|(l, _)| l.name.clone()).collect())
                }
                ClassBody::Short(_) => cur = self.short_base(cur, 0)?,
                _ => return None,
            }
        }
        None
    }

    /// Load `dir/package.mo` as class `name`, remembering `dir` for its children.
    fn load_package_dir(
        &mut self,
        dir: &Path,
        name: &str,
        parent: Option<ClassId>,
    ) -> Option<ClassId> {
        let id = self.load_class_file(&dir.join("package.mo"), name, parent)?;
        self.classes[id.0 as usize].dir = Some(dir.to_path_buf());
        Some(id)
    }

    /// Load a file that must define exactly the class `name` (one class per file).
    fn load_class_file(
        &mut self,
        path: &Path,
        name: &str,
        parent: Option<ClassId>,
    ) -> Option<ClassId> {
        let (file, sd) = match self.parse_path(path, None) {
            Ok(x) => x,
            Err(errs) => {
                self.load_errors.extend(errs);
                return None;
            }
        };
        let expected_within = parent
            .map(|p| self.classes[p.0 as usize].full_name.clone())
            .unwrap_or_default();
        let within = sd.within.as_ref().map(|w| w.dotted()).unwrap_or_default();
        if within != expected_within {
            let span = sd
                .within
                .as_ref()
                .map(|w| w.span)
                .unwrap_or(Span::new(file, 0, 0));
            self.load_errors.push(
                Diagnostic::new(
                    Code::Library,
                    format!(
                        "`{}` says `within {within};` but its place in the library is `within {expected_within};`",
                        path.display()
                    ),
                )
                .at(span)
                .with_help(format!("write `within {expected_within};` at the top of the file")),
            );
        }
        let mut defs = sd.classes.into_iter();
        let def = defs.next()?;
        if def.name.name != name {
            self.load_errors.push(
                Diagnostic::new(
                    Code::Library,
                    format!(
                        "`{}` should define class `{name}` but defines `{}`",
                        path.display(),
                        def.name.name
                    ),
                )
                .at(def.name.span)
                .with_help(format!(
                    "rename the class to `{name}` or the file to `{}.mo`",
                    def.name.name
                )),
            );
            return None;
        }
        if let Some(extra) = defs.next() {
            self.load_errors.push(
                Diagnostic::new(
                    Code::Library,
                    format!("`{}` defines more than one class", path.display()),
                )
                .at(extra.name.span)
                .with_help("a library file holds one class; move this one to a file of its own"),
            );
        }
        Some(self.push_class(def, parent, None))
    }

    /// A nested class `name` of class `id` itself (not inherited): from its body or,
    /// for directory packages, from `name.mo` / `name/package.mo` in its folder.
    pub fn local_class(&mut self, id: ClassId, name: &str) -> Option<ClassId> {
        if let Some(found) = self.classes[id.0 as usize].children.get(name) {
            return *found;
        }
        let node = &self.classes[id.0 as usize];
        let def = node.def.clone();
        let dir = node.dir.clone();
        let mut found = None;
        let nested = def.elements().find_map(|(protected, e)| match e {
            Element::Class(c) if c.name.name == name => Some((protected, c)),
            _ => None,
        });
        if let Some((protected, c)) = nested {
            let c = self.push_class(c.as_ref().clone(), Some(id), None);
            self.classes[c.0 as usize].protected = protected;
            found = Some(c);
        } else if let Some(dir) = dir {
            let sub = dir.join(name);
            if sub.join("package.mo").is_file() {
                found = self.load_package_dir(&sub, name, Some(id));
            } else {
                let file = dir.join(format!("{name}.mo"));
                if file.is_file() {
                    found = self.load_class_file(&file, name, Some(id));
                }
            }
        }
        self.classes[id.0 as usize]
            .children
            .insert(name.to_string(), found);
        found
    }

    /// Names of the nested classes of a class (body and folder), in `package.order` order
    /// when there is one. The folder is listed once per class.
    pub fn child_names(&mut self, id: ClassId) -> Rc<Vec<String>> {
        if let Some(names) = &self.classes[id.0 as usize].child_names {
            return names.clone();
        }
        let names = Rc::new(self.list_child_names(id));
        self.classes[id.0 as usize].child_names = Some(names.clone());
        names
    }

    fn list_child_names(&self, id: ClassId) -> Vec<String> {
        let node = &self.classes[id.0 as usize];
        let mut names: Vec<String> = node
            .def
            .nested_classes()
            .map(|c| c.name.name.clone())
            .collect();
        if let Some(dir) = &node.dir {
            let mut disk = Vec::new();
            if let Ok(order) = std::fs::read_to_string(dir.join("package.order")) {
                disk.extend(
                    order
                        .lines()
                        .map(|l| l.trim().to_string())
                        .filter(|l| !l.is_empty()),
                );
            }
            if let Ok(entries) = std::fs::read_dir(dir) {
                let mut found: Vec<String> = entries
                    .filter_map(|e| e.ok())
                    .filter_map(|e| {
                        let p = e.path();
                        let n = p.file_name()?.to_string_lossy().to_string();
                        if p.is_dir() && p.join("package.mo").is_file() {
                            Some(n)
                        } else if let Some(stem) = n.strip_suffix(".mo") {
                            (stem != "package").then(|| stem.to_string())
                        } else {
                            None
                        }
                    })
                    .collect();
                found.sort();
                for n in found {
                    if !disk.contains(&n) {
                        disk.push(n);
                    }
                }
            }
            for n in disk {
                if !names.contains(&n) {
                    names.push(n);
                }
            }
        }
        names
    }

    /// Resolve the base class named by a short class definition (`type A = B(...)`).
    fn short_base(&mut self, id: ClassId, depth: usize) -> Option<ClassId> {
        let def = self.classes[id.0 as usize].def.clone();
        let parent = self.classes[id.0 as usize].parent;
        match &def.body {
            ClassBody::Short(s) => {
                let scope = parent?;
                self.lookup_class_in(scope, &s.base.name, depth + 1).ok()
            }
            _ => None,
        }
    }

    /// A class member `name` of class `id`: local, inherited through `extends`, or through
    /// a short class definition's base.
    pub fn member_class(&mut self, id: ClassId, name: &str, depth: usize) -> Option<ClassId> {
        if depth > MAX_LOOKUP_DEPTH {
            return None;
        }
        if let Some(c) = self.local_class(id, name) {
            return Some(c);
        }
        if let Some(base) = self.short_base(id, depth) {
            return self.member_class(base, name, depth + 1);
        }
        for &base in self.extends_bases(id, depth).iter() {
            if let Some(c) = self.member_class(base, name, depth + 1) {
                return Some(c);
            }
        }
        None
    }

    /// The resolved base classes of a long class's `extends` clauses (unresolvable ones
    /// are skipped here; the flattener reports them). Resolved once per class; a class
    /// whose bases are being resolved further up the call chain has none here (see
    /// `resolving_bases`).
    pub fn extends_bases(&mut self, id: ClassId, depth: usize) -> Rc<Vec<ClassId>> {
        if let Some(b) = &self.classes[id.0 as usize].bases {
            return b.clone();
        }
        if let Some(at) = self.resolving_bases.iter().position(|c| *c == id) {
            self.lowest_guard_hit = self.lowest_guard_hit.min(at);
            return Rc::new(Vec::new());
        }
        let position = self.resolving_bases.len();
        self.resolving_bases.push(id);
        let outer_hit = std::mem::replace(&mut self.lowest_guard_hit, usize::MAX);
        let def = self.classes[id.0 as usize].def.clone();
        let mut out = Vec::new();
        let mut complete = true;
        for (_, e) in def.elements() {
            if let Element::Extends(ext) = e {
                // Base names are looked up without this class's own inherited members.
                match self.lookup_class_local_first(id, &ext.base, depth + 1) {
                    Ok(b) if b != id => out.push(b),
                    Ok(_) => {}
                    Err(_) => complete = false,
                }
            }
        }
        self.resolving_bases.pop();
        let hit = std::mem::replace(&mut self.lowest_guard_hit, outer_hit);
        self.lowest_guard_hit = self.lowest_guard_hit.min(hit);
        let out = Rc::new(out);
        // Cached unless it saw an outer class's unfinished bases (a hit on this class
        // itself is the rule above, not a gap) or a base failed (perhaps at the depth limit).
        if complete && (hit == usize::MAX || hit >= position) {
            self.classes[id.0 as usize].bases = Some(out.clone());
        }
        out
    }

    fn lookup_class_local_first(
        &mut self,
        scope: ClassId,
        name: &Name,
        depth: usize,
    ) -> Result<ClassId, Diagnostic> {
        let Some(first) = name.parts.first().map(|p| &p.name) else {
            return Err(Diagnostic::new(Code::UnknownClass, "empty class name").at(name.span));
        };
        if !name.global {
            if let Some(c) = self.local_class(scope, first) {
                return self.resolve_rest(c, name, 1, depth, scope);
            }
        }
        match self.classes[scope.0 as usize].parent {
            Some(p) if !name.global => self.lookup_class_in(p, name, depth),
            _ => self.lookup_global(name, depth),
        }
    }

    /// A component declared in class `id` (locally or inherited), as (declaring class).
    pub fn member_component(&mut self, id: ClassId, name: &str, depth: usize) -> Option<ClassId> {
        if depth > MAX_LOOKUP_DEPTH {
            return None;
        }
        let def = self.classes[id.0 as usize].def.clone();
        let here = def
            .elements()
            .any(|(_, e)| matches!(e, Element::Component(c) if c.name.name == name));
        if here {
            return Some(id);
        }
        if let Some(base) = self.short_base(id, depth) {
            // `package P = Pa`: P's components are Pa's.
            return self.member_component(base, name, depth + 1);
        }
        for &base in self.extends_bases(id, depth).iter() {
            if let Some(c) = self.member_component(base, name, depth + 1) {
                return Some(c);
            }
        }
        None
    }

    /// Look up a class name from inside class `scope` (Modelica §5.3).
    pub fn lookup_class_in(
        &mut self,
        scope: ClassId,
        name: &Name,
        depth: usize,
    ) -> Result<ClassId, Diagnostic> {
        let parts: Vec<String> = name.parts.iter().map(|p| p.name.clone()).collect();
        match self.lookup_in(Some(scope), name.global, &parts, depth)? {
            Found::Class(c) => Ok(c),
            Found::Component { .. } => Err(Diagnostic::new(
                Code::UnknownClass,
                format!("`{}` is a component, not a class", name.dotted()),
            )
            .at(name.span)),
            Found::EnumLiteral { .. } => Err(Diagnostic::new(
                Code::UnknownClass,
                format!("`{}` is an enumeration literal, not a class", name.dotted()),
            )
            .at(name.span)),
        }
        .map_err(|d: Diagnostic| if d.span.is_none() { d.at(name.span) } else { d })
    }

    fn lookup_global(&mut self, name: &Name, depth: usize) -> Result<ClassId, Diagnostic> {
        let parts: Vec<String> = name.parts.iter().map(|p| p.name.clone()).collect();
        match self.lookup_in(None, true, &parts, depth) {
            Ok(Found::Class(c)) => Ok(c),
            Ok(_) => Err(Diagnostic::new(
                Code::UnknownClass,
                format!("`{}` is not a class", name.dotted()),
            )
            .at(name.span)),
            Err(d) => Err(d.at(name.span)),
        }
    }

    fn resolve_rest(
        &mut self,
        start: ClassId,
        name: &Name,
        from: usize,
        depth: usize,
        written_in: ClassId,
    ) -> Result<ClassId, Diagnostic> {
        let parts: Vec<String> = name.parts.iter().map(|p| p.name.clone()).collect();
        match self.resolve_members_from(start, &parts[from..], depth, Some(written_in))? {
            Found::Class(c) => Ok(c),
            _ => Err(Diagnostic::new(
                Code::UnknownClass,
                format!("`{}` is not a class", name.dotted()),
            )
            .at(name.span)),
        }
    }

    /// A class made while flattening (a redeclaration `redeclare model M = B(k = 2)`):
    /// its names are looked up in `parent`, but `parent` does not list it as a member.
    pub fn add_detached_class(&mut self, def: ClassDef, parent: ClassId) -> ClassId {
        self.push_class(def, Some(parent), None)
    }

    /// Resolve `parts` inside class `start`: classes, then a component ends the walk.
    pub fn resolve_members(
        &mut self,
        start: ClassId,
        parts: &[String],
        depth: usize,
    ) -> Result<Found, Diagnostic> {
        self.resolve_members_from(start, parts, depth, None)
    }

    /// `resolve_members` for a name written in class `from`: the parts are reached by dot
    /// notation, so none may be a protected element (spec 4.1) unless `from` is inside
    /// the class that declares it.
    pub fn resolve_members_from(
        &mut self,
        start: ClassId,
        parts: &[String],
        depth: usize,
        from: Option<ClassId>,
    ) -> Result<Found, Diagnostic> {
        let mut cur = start;
        for (i, p) in parts.iter().enumerate() {
            if let Some(c) = self.member_class(cur, p, depth) {
                if let Some(from) = from {
                    let declared_in = self.classes[c.0 as usize].parent;
                    if self.classes[c.0 as usize].protected
                        && !declared_in.is_some_and(|d| self.encloses(d, from))
                    {
                        return Err(self.protected_access(cur, p, "class"));
                    }
                }
                cur = c;
                continue;
            }
            if let Some(literals) = self.enumeration_literals(cur) {
                if let Some(k) = literals.iter().position(|l| l == p) {
                    if i + 1 == parts.len() {
                        return Ok(Found::EnumLiteral {
                            class: cur,
                            index: k + 1,
                        });
                    }
                    let full = self.classes[cur.0 as usize].full_name.clone();
                    return Err(Diagnostic::new(
                        Code::UnknownName,
                        format!(
                            "`{full}.{p}` is an enumeration literal and has no element `{}`",
                            parts[i + 1]
                        ),
                    ));
                }
                let full = self.classes[cur.0 as usize].full_name.clone();
                let mut d = Diagnostic::new(
                    Code::UnknownName,
                    format!("the enumeration `{full}` has no literal `{p}`"),
                );
                d = match closest(p, literals.iter().cloned()) {
                    Some(s) => d.with_help(format!("did you mean `{full}.{s}`?")),
                    None => d.with_help(format!("its literals are {}", literals.join(", "))),
                };
                return Err(d);
            }
            if let Some(owner) = self.member_component(cur, p, depth) {
                if let Some(from) = from {
                    if self.component_protected(owner, p) && !self.encloses(owner, from) {
                        return Err(self.protected_access(cur, p, "element"));
                    }
                }
                return Ok(Found::Component {
                    owner,
                    name: p.clone(),
                    rest: parts[i + 1..].to_vec(),
                });
            }
            let full = self.classes[cur.0 as usize].full_name.clone();
            let mut d =
                Diagnostic::new(Code::UnknownClass, format!("`{full}` has no element `{p}`"));
            if let Some(s) = self.suggest_member(cur, p) {
                d = d.with_help(format!("did you mean `{full}.{s}`?"));
            }
            return Err(d);
        }
        Ok(Found::Class(cur))
    }

    /// `class` is `inner` or encloses it (lexically).
    fn encloses(&self, class: ClassId, inner: ClassId) -> bool {
        let mut cur = Some(inner);
        while let Some(c) = cur {
            if c == class {
                return true;
            }
            cur = self.classes[c.0 as usize].parent;
        }
        false
    }

    /// The component `name` declared in `owner` is in a protected section.
    fn component_protected(&self, owner: ClassId, name: &str) -> bool {
        self.classes[owner.0 as usize]
            .def
            .elements()
            .any(|(protected, e)| {
                protected && matches!(e, Element::Component(c) if c.name.name == name)
            })
    }

    fn protected_access(&self, cur: ClassId, p: &str, what: &str) -> Diagnostic {
        let full = self.classes[cur.0 as usize].full_name.clone();
        Diagnostic::new(
            Code::InvalidUse,
            format!("the {what} `{p}` is protected in `{full}` and cannot be reached as `{full}.{p}` from outside it"),
        )
        .with_help(format!(
            "protected elements are only visible inside their class and the classes extending it, by their simple name (spec 4.1); move `{p}` to a public section of `{full}`, or refer to it from inside"
        ))
    }

    /// Lexical lookup of a (possibly qualified) name from `scope` (None: top level).
    pub fn lookup_in(
        &mut self,
        scope: Option<ClassId>,
        global: bool,
        parts: &[String],
        depth: usize,
    ) -> Result<Found, Diagnostic> {
        self.lookup_in_from(scope, global, parts, depth, scope)
    }

    /// `lookup_in` for a name written in class `from` (visibility checked from there).
    pub fn lookup_in_from(
        &mut self,
        scope: Option<ClassId>,
        global: bool,
        parts: &[String],
        depth: usize,
        from: Option<ClassId>,
    ) -> Result<Found, Diagnostic> {
        if depth > MAX_LOOKUP_DEPTH {
            return Err(Diagnostic::new(
                Code::Cycle,
                format!(
                    "lookup of `{}` does not terminate (cyclic definitions)",
                    parts.join(".")
                ),
            ));
        }
        let Some(first) = parts.first() else {
            return Err(Diagnostic::new(Code::UnknownClass, "empty name"));
        };
        if !global {
            let mut cur = scope;
            while let Some(s) = cur {
                if let Some(found) = self.lookup_first_in_class(s, first, depth)? {
                    return match found {
                        Found::Class(c) => self.resolve_members_from(c, &parts[1..], depth, from),
                        Found::Component { owner, name, .. } => Ok(Found::Component {
                            owner,
                            name,
                            rest: parts[1..].to_vec(),
                        }),
                        lit @ Found::EnumLiteral { .. } => Ok(lit),
                    };
                }
                if self.classes[s.0 as usize].def.encapsulated {
                    break;
                }
                cur = self.classes[s.0 as usize].parent;
            }
        }
        match self.top_level(first) {
            Some(c) => self.resolve_members_from(c, &parts[1..], depth, from),
            None => {
                let mut d = Diagnostic::new(
                    Code::UnknownClass,
                    format!("unknown class `{}`", parts.join(".")),
                );
                if let Some(s) = self.suggest_top(first, scope) {
                    d = d.with_help(format!("did you mean `{s}`?"));
                } else {
                    d = d.with_help(
                        "check the spelling, or add the library that defines it with `--lib DIR`",
                    );
                }
                Err(d)
            }
        }
    }

    /// The first part of a name inside one class: nested classes, components, inherited
    /// ones, then the class's imports.
    fn lookup_first_in_class(
        &mut self,
        s: ClassId,
        first: &str,
        depth: usize,
    ) -> Result<Option<Found>, Diagnostic> {
        if let Some(c) = self.member_class(s, first, depth + 1) {
            return Ok(Some(Found::Class(c)));
        }
        if let Some(owner) = self.member_component(s, first, depth + 1) {
            return Ok(Some(Found::Component {
                owner,
                name: first.to_string(),
                rest: vec![],
            }));
        }
        let def = self.classes[s.0 as usize].def.clone();
        let mut hits: Vec<(Found, Span)> = Vec::new();
        let mut wildcard: Vec<(Found, Span)> = Vec::new();
        for (_, e) in def.elements() {
            let Element::Import(imp) = e else { continue };
            let as_parts = |n: &Name| n.parts.iter().map(|p| p.name.clone()).collect::<Vec<_>>();
            match &imp.kind {
                ImportKind::Qualified(n) => {
                    if n.parts.last().map(|p| p.name == first).unwrap_or(false) {
                        hits.push((
                            self.lookup_in_from(None, true, &as_parts(n), depth + 1, Some(s))
                                .map_err(|d| d.at(n.span))?,
                            imp.span,
                        ));
                    }
                }
                ImportKind::Renaming(alias, n) => {
                    if alias.name == first {
                        hits.push((
                            self.lookup_in_from(None, true, &as_parts(n), depth + 1, Some(s))
                                .map_err(|d| d.at(n.span))?,
                            imp.span,
                        ));
                    }
                }
                ImportKind::Multiple(n, names) => {
                    if names.iter().any(|i| i.name == first) {
                        let mut p = as_parts(n);
                        p.push(first.to_string());
                        hits.push((
                            self.lookup_in_from(None, true, &p, depth + 1, Some(s))
                                .map_err(|d| d.at(n.span))?,
                            imp.span,
                        ));
                    }
                }
                ImportKind::Unqualified(n) => {
                    let pkg = self
                        .lookup_in(None, true, &as_parts(n), depth + 1)
                        .map_err(|d| d.at(n.span))?;
                    if let Found::Class(p) = pkg {
                        // Protected elements are not imported (spec 5.3.1).
                        if let Some(c) = self
                            .member_class(p, first, depth + 1)
                            .filter(|c| !self.classes[c.0 as usize].protected)
                        {
                            wildcard.push((Found::Class(c), imp.span));
                        } else if let Some(owner) = self
                            .member_component(p, first, depth + 1)
                            .filter(|o| !self.component_protected(*o, first))
                        {
                            wildcard.push((
                                Found::Component {
                                    owner,
                                    name: first.to_string(),
                                    rest: vec![],
                                },
                                imp.span,
                            ));
                        }
                    }
                }
            }
        }
        let pick = if hits.is_empty() { wildcard } else { hits };
        if pick.len() > 1 && pick.iter().any(|(f, _)| *f != pick[0].0) {
            let mut d = Diagnostic::new(
                Code::AmbiguousName,
                format!("`{first}` is imported more than once with different meanings"),
            )
            .at(pick[0].1);
            for (_, s) in &pick[1..] {
                d = d.also(*s, "also imported here");
            }
            return Err(d.with_help(
                "remove one of the imports or use a renaming import `import X = A.B;`",
            ));
        }
        Ok(pick.into_iter().next().map(|(f, _)| f))
    }

    fn suggest_member(&mut self, id: ClassId, wrong: &str) -> Option<String> {
        let names = self.child_names(id);
        let node = &self.classes[id.0 as usize];
        let comps = node.def.elements().filter_map(|(_, e)| match e {
            Element::Component(c) => Some(c.name.name.clone()),
            _ => None,
        });
        closest(wrong, names.iter().cloned().chain(comps))
    }

    fn suggest_top(&mut self, wrong: &str, scope: Option<ClassId>) -> Option<String> {
        let mut cands: Vec<String> = self
            .top
            .iter()
            .filter(|(_, v)| v.is_some())
            .map(|(k, _)| k.clone())
            .collect();
        let mut cur = scope;
        while let Some(s) = cur {
            cands.extend(self.child_names(s).iter().cloned());
            cur = self.classes[s.0 as usize].parent;
        }
        cands.extend(self.root_entries().iter().cloned());
        closest(wrong, cands.into_iter())
    }

    /// Class names in the root folders of the search path (listed once).
    fn root_entries(&mut self) -> Rc<Vec<String>> {
        if let Some(e) = &self.root_entries {
            return e.clone();
        }
        let mut names = Vec::new();
        for Root::Folder(r) in &self.roots {
            if let Ok(entries) = std::fs::read_dir(r) {
                for e in entries.filter_map(|e| e.ok()) {
                    let n = e.file_name().to_string_lossy().to_string();
                    names.push(n.strip_suffix(".mo").unwrap_or(&n).to_string());
                }
            }
        }
        let names = Rc::new(names);
        self.root_entries = Some(names.clone());
        names
    }
}

/// The `within` prefix of a file, read without loading it (empty if none or unreadable).
fn within_of(path: &Path) -> Vec<String> {
    let Ok(text) = std::fs::read_to_string(path) else {
        return Vec::new();
    };
    let (tree, _) = syntax::parse(FileId(u32::MAX), &text);
    tree.and_then(|t| t.within)
        .map(|w| w.parts.iter().map(|p| p.name.clone()).collect())
        .unwrap_or_default()
}

/// The candidate closest to `wrong` by edit distance, if close enough to be a typo.
pub fn closest(wrong: &str, candidates: impl Iterator<Item = String>) -> Option<String> {
    let limit = (wrong.chars().count() / 3).max(1);
    candidates
        .filter(|c| c != wrong)
        .map(|c| (edit_distance(&wrong.to_lowercase(), &c.to_lowercase()), c))
        .filter(|(d, _)| *d <= limit)
        .min_by(|a, b| a.0.cmp(&b.0).then(a.1.cmp(&b.1)))
        .map(|(_, c)| c)
}

fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.iter().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edit_distance_counts_single_edits() {
        assert_eq!(edit_distance("inertia", "inertia"), 0);
        assert_eq!(edit_distance("inertia", "inerta"), 1);
        assert_eq!(edit_distance("abc", "xyz"), 3);
        assert_eq!(
            closest(
                "Inerta",
                vec!["Inertia".to_string(), "Spring".to_string()].into_iter()
            ),
            Some("Inertia".to_string())
        );
    }
}
