//! The generator as a library on `proc_macro2` tokens, fed 10,000 random leg
//! declarations: valid ones, and mutations of them (tokens dropped, swapped,
//! duplicated, replaced by random tokens and literals, huge, tiny and
//! NaN-like numbers). It must never panic, and whatever it returns, code or
//! `compile_error!`s, must parse; valid declarations must not be refused.

use proptest::prelude::*;
use proptest::test_runner::Config;

/// One valid declaration, planar or spatial, as space-separated tokens.
fn declaration(planar: bool) -> impl Strategy<Value = Vec<String>> {
    let joints = prop::collection::vec(
        (
            any::<bool>(),
            0usize..3,
            any::<bool>(),
            0usize..4,
            -3.0f64..3.0,
        ),
        1..5,
    );
    (joints, any::<bool>()).prop_map(move |(joints, with_param)| {
        let mut t: Vec<String> = Vec::new();
        let push = |t: &mut Vec<String>, s: &str| t.extend(s.split(' ').map(String::from));
        push(
            &mut t,
            if planar {
                "pub planar leg L {"
            } else {
                "spatial leg L {"
            },
        );
        if with_param {
            push(&mut t, "param a , b ;");
        }
        for (i, (revolute, axis, active, offset, value)) in joints.iter().enumerate() {
            let axis_name = if planar {
                if *revolute {
                    "z"
                } else {
                    ["x", "y", "x"][*axis]
                }
            } else {
                ["x", "y", "z"][*axis]
            };
            let kind = if *revolute { "revolute" } else { "prismatic" };
            let prep = if *revolute { "about" } else { "along" };
            let act = if *active { " , active" } else { "" };
            push(&mut t, &format!("{kind} q{i}x {prep} {axis_name}{act} ;"));
            let c = format!("{value:.3}");
            let c = match c.strip_prefix('-') {
                Some(magnitude) => format!("- {magnitude}"),
                None => c,
            };
            let e = match offset {
                0 => c,
                1 if with_param => format!("a * {c}"),
                2 if with_param => "b + 0.5".to_string(),
                _ => format!("( {c} ) / 2"),
            };
            if planar {
                push(&mut t, &format!("translate ( {e} , 0.1 ) ;"));
            } else {
                push(&mut t, &format!("translate ( {e} , 0 , 0.2 ) ;"));
                push(&mut t, "rotate ( x , pi / 3 ) ;");
            }
        }
        if with_param {
            push(
                &mut t,
                if planar {
                    "translate ( a , b ) ;"
                } else {
                    "translate ( a , b , 0 ) ;"
                },
            );
        }
        push(&mut t, "}");
        t
    })
}

const VOCABULARY: &[&str] = &[
    "revolute",
    "prismatic",
    "translate",
    "rotate",
    "param",
    "about",
    "along",
    "active",
    "passive",
    "leg",
    "planar",
    "spatial",
    "x",
    "y",
    "z",
    "-",
    "+",
    "*",
    "/",
    ",",
    ";",
    "(",
    ")",
    "{",
    "}",
    "pi",
    "sqrt",
    "1e308",
    "1e400",
    "1e-320",
    "NaN",
    "inf",
    "0",
    "0.0",
    "-0.0",
    "3",
    "q",
    "T",
    "t0",
    "sin_a",
    "a",
    "b",
    "\"str\"",
    "'c'",
    "1u8",
    "2.5f32",
    "#",
    "[",
    "]",
    "::",
    "=",
    "!",
    "&",
    "..",
];

#[derive(Clone, Debug)]
enum Mutation {
    Drop(usize),
    Swap(usize, usize),
    Duplicate(usize),
    Replace(usize, usize),
}

fn mutations() -> impl Strategy<Value = Vec<Mutation>> {
    let one = prop_oneof![
        any::<usize>().prop_map(Mutation::Drop),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::Swap(a, b)),
        any::<usize>().prop_map(Mutation::Duplicate),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::Replace(a, b)),
    ];
    prop::collection::vec(one, 0..4)
}

fn apply(mut tokens: Vec<String>, mutations: &[Mutation]) -> Vec<String> {
    for m in mutations {
        let n = tokens.len();
        if n == 0 {
            break;
        }
        match *m {
            Mutation::Drop(i) => {
                tokens.remove(i % n);
            }
            Mutation::Swap(i, j) => tokens.swap(i % n, j % n),
            Mutation::Duplicate(i) => {
                let t = tokens[i % n].clone();
                tokens.insert(i % n, t);
            }
            Mutation::Replace(i, w) => tokens[i % n] = VOCABULARY[w % VOCABULARY.len()].to_string(),
        }
    }
    tokens
}

/// Expands `tokens` with `edits` applied: the expansion must parse, a
/// valid declaration must not be refused, and code that is not refused
/// must have the leg's kinematics.
fn expands(tokens: Vec<String>, edits: &[Mutation]) -> Result<(), TestCaseError> {
    let valid = edits.is_empty();
    let text = apply(tokens, edits).join(" ");
    // Unbalanced delimiters do not even lex: the compiler refuses those
    // before the macro sees them.
    let Ok(stream) = text.parse::<proc_macro2::TokenStream>() else {
        return Err(TestCaseError::reject("does not lex"));
    };
    let expanded = kinematics_codegen::leg(stream);
    let parsed = syn::parse2::<syn::File>(expanded.clone());
    prop_assert!(parsed.is_ok(), "the expansion of {text} does not parse");
    let refused = expanded.to_string().contains("compile_error");
    prop_assert!(
        !(valid && refused),
        "a valid declaration was refused: {text}\n{expanded}"
    );
    if !refused {
        prop_assert!(expanded.to_string().contains("fn kinematics"));
    }
    Ok(())
}

// Planar and spatial declarations apart, 5,000 of each, so that the two
// run side by side.
proptest! {
    #![proptest_config(Config { cases: 5_000, max_global_rejects: 25_000, failure_persistence: None, ..Config::default() })]

    #[test]
    fn no_planar_declaration_panics_the_generator(tokens in declaration(true), edits in mutations()) {
        expands(tokens, &edits)?;
    }

    #[test]
    fn no_spatial_declaration_panics_the_generator(tokens in declaration(false), edits in mutations()) {
        expands(tokens, &edits)?;
    }
}
