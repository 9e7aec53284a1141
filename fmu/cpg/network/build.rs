//! Generates the network's parameter table from the contract, `modelDescription/cpg.toml`: each
//! parameter's name, start value, bounds and unit are written there once, with its place in
//! [`Params`] (`field`). From it come `Default` for `Params` and its parts, the bounds
//! [`Params::validate`] checks, and `Params::get`/`set` by table index (the FMU maps its
//! parameters through them), so none of these is written by hand.

use fmi2_model_description::codegen::f64_literal;
use fmi2_model_description::{source, BaseType};
use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::Path;

/// The Rust type of each struct along the fields' paths (`[]` for an array element).
const TYPES: [(&str, &str); 9] = [
    ("", "Params"),
    ("rg", "RgParams"),
    ("cpg[]", "CpgParams"),
    ("weights", "Weights"),
    ("sensors", "SensorParams"),
    ("reflex", "ReflexParams"),
    ("stance", "StanceParams"),
    ("tonic", "TonicParams"),
    ("speed", "SpeedParams"),
];

enum Node {
    Struct(Vec<(String, Node)>),
    Array(BTreeMap<usize, Node>),
    Leaf(String),
}

enum Step {
    Field(String),
    Index(usize),
}

/// `cpg[2].pf_alpha` → Field(cpg), Index(2), Field(pf_alpha).
fn steps(path: &str) -> Vec<Step> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let (name, rest) = part.split_once('[').map_or((part, ""), |(n, r)| (n, r));
        out.push(Step::Field(name.to_string()));
        for index in rest.split('[').filter(|s| !s.is_empty()) {
            let i = index
                .trim_end_matches(']')
                .parse()
                .unwrap_or_else(|_| panic!("field {path}: bad index {index}"));
            out.push(Step::Index(i));
        }
    }
    out
}

fn insert(node: &mut Node, steps: &[Step], leaf: String, path: &str) {
    let Some((first, rest)) = steps.split_first() else {
        *node = Node::Leaf(leaf);
        return;
    };
    let child = match (node, first) {
        (Node::Struct(fields), Step::Field(name)) => {
            if !fields.iter().any(|(n, _)| n == name) {
                let fresh = match rest.first() {
                    Some(Step::Index(_)) => Node::Array(BTreeMap::new()),
                    _ => Node::Struct(Vec::new()),
                };
                fields.push((name.clone(), fresh));
            }
            &mut fields.iter_mut().find(|(n, _)| n == name).expect("inserted").1
        }
        (Node::Array(items), Step::Index(i)) => items.entry(*i).or_insert_with(|| match rest.first() {
            Some(Step::Index(_)) => Node::Array(BTreeMap::new()),
            _ => Node::Struct(Vec::new()),
        }),
        _ => panic!("field {path}: mixes a struct and an array at one place"),
    };
    insert(child, rest, leaf, path);
}

/// The literal of a node; `at` its type path (`reflex`, `cpg[]`).
fn literal(node: &Node, at: &str) -> String {
    match node {
        Node::Leaf(x) => x.clone(),
        Node::Array(items) => {
            assert!(
                items.keys().copied().eq(0..items.len()),
                "{at}: the array's indices must be 0, 1, …"
            );
            let each: Vec<String> = items.values().map(|n| literal(n, &format!("{at}[]"))).collect();
            format!("[{}]", each.join(", "))
        }
        Node::Struct(fields) => {
            let ty = TYPES
                .iter()
                .find(|(p, _)| *p == at)
                .unwrap_or_else(|| panic!("no Rust type for the struct at {at:?}: add it to TYPES"))
                .1;
            let each: Vec<String> = fields
                .iter()
                .map(|(n, child)| {
                    let inner = if at.is_empty() { n.clone() } else { format!("{at}.{n}") };
                    format!("{n}: {}", literal(child, &inner))
                })
                .collect();
            format!("{ty} {{ {} }}", each.join(", "))
        }
    }
}

fn main() {
    let contract = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../modelDescription/cpg.toml");
    println!("cargo:rerun-if-changed={}", contract.display());
    let md = source::read(&contract).unwrap_or_else(|e| panic!("{e}"));
    let fields = source::fields(&contract).unwrap_or_else(|e| panic!("{e}"));
    let mut table = String::new();
    let mut root = Node::Struct(Vec::new());
    let (mut get, mut set) = (String::new(), String::new());
    for (i, (name, field)) in fields.iter().enumerate() {
        let v = md.variable(name).expect("a field names a variable of the contract");
        let flag = v.base_type() == Some(BaseType::Boolean);
        let start = v
            .start()
            .unwrap_or_else(|| panic!("{name}: a parameter needs a start value"));
        writeln!(
            table,
            "    Parameter {{ name: {name:?}, start: {}, min: {}, max: {}, unit: {:?}, flag: {flag} }},",
            f64_literal(start),
            f64_literal(v.min().unwrap_or(f64::NEG_INFINITY)),
            f64_literal(v.max().unwrap_or(f64::INFINITY)),
            v.unit().unwrap_or("")
        )
        .unwrap();
        let leaf = if flag {
            (start != 0.0).to_string()
        } else {
            f64_literal(start)
        };
        insert(&mut root, &steps(field), leaf, field);
        if flag {
            writeln!(get, "            {i} => self.{field} as u8 as f64,").unwrap();
            writeln!(set, "            {i} => self.{field} = x != 0.0,").unwrap();
        } else {
            writeln!(get, "            {i} => self.{field},").unwrap();
            writeln!(set, "            {i} => self.{field} = x,").unwrap();
        }
    }
    let mut out = String::from("// @generated by build.rs from modelDescription/cpg.toml; do not edit.\n");
    writeln!(
        out,
        "/// Every parameter of the network, in the contract's order.\npub const PARAMETERS: [Parameter; {}] = [\n{table}];\n",
        fields.len()
    )
    .unwrap();
    writeln!(
        out,
        "impl Default for Params {{\n    /// The contract's start values.\n    fn default() -> Self {{\n        {}\n    }}\n}}\n",
        literal(&root, "")
    )
    .unwrap();
    // the parts that appear once have the contract's start values as their own default
    if let Node::Struct(parts) = &root {
        for (name, part) in parts {
            if let (Node::Struct(_), Some((_, ty))) = (part, TYPES.iter().find(|(p, _)| p == name)) {
                writeln!(
                    out,
                    "impl Default for {ty} {{\n    /// The contract's start values.\n    fn default() -> Self {{\n        {}\n    }}\n}}\n",
                    literal(part, name)
                )
                .unwrap();
            }
        }
    }
    writeln!(
        out,
        "impl Params {{\n    /// The value of parameter `i` of [`PARAMETERS`] (a switch as 0 or 1; NaN past the table).\n    \
         pub fn get(&self, i: usize) -> f64 {{\n        match i {{\n{get}            _ => f64::NAN,\n        }}\n    }}\n\n    \
         /// Set parameter `i` of [`PARAMETERS`] (a switch is on for any value but 0; nothing past the table).\n    \
         pub fn set(&mut self, i: usize, x: f64) {{\n        match i {{\n{set}            _ => {{}}\n        }}\n    }}\n}}"
    )
    .unwrap();
    let out_dir = std::env::var("OUT_DIR").expect("OUT_DIR is set by cargo");
    std::fs::write(Path::new(&out_dir).join("parameters.rs"), out).expect("write the parameter table");
}
