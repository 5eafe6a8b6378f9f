//! The one place the simulator calls the grounding pipeline (`normnav-perception`), so
//! its API can change behind this adapter: a cloud and the camera's masks in, a runtime
//! frame out, and the prompt a segmenter is given.

use perception::calib::Calibration;
use perception::{Detection, Perception, PerceptionConfig};
use runtime::frame::{GridSource, Pose, RollingWindow};
use runtime::{Frame, Program};
use vocab::fold;

/// Grounding for one program: tracks across ticks, and the phrases of its prompt.
#[derive(Debug, Clone)]
pub struct Grounding {
    perception: Perception,
    /// `(folded label, prompt phrase)`: every label of a prompted class, for the segmenter.
    phrases: Vec<(String, String)>,
}

impl Grounding {
    /// Grounding with the program's vocabulary and heights, producing frames on `window`.
    pub fn new(calib: Calibration, program: &Program, window: RollingWindow) -> Result<Self, String> {
        let config = PerceptionConfig {
            grid: GridSource::Rolling { rolling: window },
            ..PerceptionConfig::default()
        };
        let perception = Perception::new(calib, Some(program), config).map_err(|e| e.to_string())?;
        Ok(Self {
            phrases: prompt_phrases(program),
            perception,
        })
    }

    /// The prompt phrase a segmenter answers for a thing of this class, if the prompt asks
    /// for it (by the class's name, synonyms or plurals, as an open-vocabulary segmenter
    /// matches a lawn to `grass.`).
    pub fn answer(&self, class: &str) -> Option<String> {
        let folded = fold(class);
        self.phrases.iter().find(|(l, _)| *l == folded).map(|(_, p)| p.clone())
    }

    /// One tick of grounding.
    pub fn process(&mut self, cloud: &[[f64; 3]], detections: &[Detection], pose: Pose) -> Result<Frame, String> {
        self.perception
            .process(cloud, detections, pose)
            .map_err(|e| e.to_string())
    }
}

/// Every label of every class whose prompt phrase is in the program's prompt, with the phrase.
fn prompt_phrases(program: &Program) -> Vec<(String, String)> {
    let asked: Vec<String> = program
        .vocabulary
        .prompt
        .split('.')
        .map(fold)
        .filter(|p| !p.is_empty())
        .collect();
    let mut out = Vec::new();
    for class in &program.vocabulary.classes {
        let phrase = class.prompt.split('.').map(fold).find(|p| asked.contains(p));
        let Some(phrase) = phrase else { continue };
        let labels = std::iter::once(class.name.as_str()).chain(class.labels.iter().map(String::as_str));
        out.extend(labels.map(|l| (fold(l), phrase.clone())));
    }
    out
}
