//! A suite: every `*.yaml` / `*.yml` file under a folder (sorted by path), each a
//! scenario, their ids unique.

use crate::bench::SuiteScenario;
use sim::scenario::{Scenario, ScenarioError};
use std::path::{Path, PathBuf};

/// The scenario files under `dir`, sorted; a file given instead is a suite of one.
pub fn scenario_files(dir: &Path) -> Result<Vec<PathBuf>, String> {
    if dir.is_file() {
        return Ok(vec![dir.to_path_buf()]);
    }
    let mut files = Vec::new();
    collect(dir, &mut files)?;
    files.sort();
    if files.is_empty() {
        return Err(format!("`{}` holds no scenario file (*.yaml)", dir.display()));
    }
    Ok(files)
}

fn collect(dir: &Path, files: &mut Vec<PathBuf>) -> Result<(), String> {
    let entries = std::fs::read_dir(dir).map_err(|e| format!("cannot read `{}`: {e}", dir.display()))?;
    for entry in entries {
        let path = entry
            .map_err(|e| format!("cannot read `{}`: {e}", dir.display()))?
            .path();
        if path.is_dir() {
            collect(&path, files)?;
        } else if path.extension().is_some_and(|e| e == "yaml" || e == "yml") {
            files.push(path);
        }
    }
    Ok(())
}

/// Parses the files' texts `(name, text)`; every bad file is reported, not only the first.
pub fn load(texts: &[(String, String)]) -> Result<Vec<SuiteScenario>, Vec<ScenarioError>> {
    let mut suite = Vec::new();
    let mut errors = Vec::new();
    for (file, text) in texts {
        match Scenario::load(file, text) {
            Ok(scenario) => match suite.iter().find(|s: &&SuiteScenario| s.scenario.id == scenario.id) {
                Some(first) => errors.push(ScenarioError {
                    file: file.clone(),
                    field: "id".to_string(),
                    message: format!(
                        "`{}` is also the id of {}; ids name output files and must be unique",
                        scenario.id, first.file
                    ),
                }),
                None => suite.push(SuiteScenario {
                    file: file.clone(),
                    scenario,
                }),
            },
            Err(e) => errors.push(e),
        }
    }
    if errors.is_empty() {
        Ok(suite)
    } else {
        Err(errors)
    }
}
