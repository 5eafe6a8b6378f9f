//! The one place the simulator calls the grounding pipeline (`normnav-perception`), so
//! its API can change behind this adapter: a cloud and the camera's masks in, a runtime
//! frame out, and the prompt a segmenter is given.

use perception::calib::Calibration;
use perception::dbscan::DbscanParams;
use perception::{Detection, Perception, PerceptionConfig};
use runtime::frame::{GridSource, Pose, RollingWindow};
use runtime::{Frame, Program};
use vocab::fold;

/// DBSCAN radius for the simulated scan, m. The real MID-360 returns some 20,000 points a
/// tenth of a second and the authors cluster with 0.2 m; the simulated scan casts a
/// tenth of that (`sensors::RigConfig`), so ground returns a few metres ahead lie up to
/// a metre apart and the radius is widened to join them.
pub const SIM_DBSCAN_EPS_M: f64 = 0.6;
/// DBSCAN core points for the simulated scan (the real value, 20, scaled like the scan).
pub const SIM_DBSCAN_MIN_POINTS: usize = 4;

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
        let mut config = PerceptionConfig {
            grid: GridSource::Rolling { rolling: window },
            ..PerceptionConfig::default()
        };
        config.dbscan = DbscanParams {
            eps: SIM_DBSCAN_EPS_M,
            min_points: SIM_DBSCAN_MIN_POINTS,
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
