//! The LLM back end's sentence check ([`nl::llm::check::off_sentence`]) against the
//! corpora: every rule a corpus expects must pass it, or the check would send correct
//! answers back for repair (and refuse them).

use compiler::ontology::Ontology;
use nl::corpus::{self, Expected};
use nl::llm::check::off_sentence;
use std::path::PathBuf;

fn corpus_file(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/corpus")
        .join(name)
}

#[test]
fn every_expected_rule_of_the_corpora_passes_the_sentence_check() {
    let ontology = Ontology::embedded();
    let mut checked = 0;
    let mut refused = Vec::new();
    for name in ["instructions.yaml", "heldout.yaml", "heldout-2.yaml", "heldout-3.yaml"] {
        for entry in corpus::load(corpus_file(name)).unwrap() {
            let Expected::Rules(tuples) = &entry.expected else {
                continue;
            };
            for tuple in tuples {
                checked += 1;
                if let Some(why) = off_sentence(tuple.object.as_deref(), &entry.sentence, &ontology) {
                    refused.push(format!("{name}: {:?} {:?}: {why}", entry.sentence, tuple.object));
                }
            }
        }
    }
    assert!(checked > 200, "only {checked} expected rules");
    assert!(refused.is_empty(), "{} refused:\n{}", refused.len(), refused.join("\n"));
}
