//! Objects across frames: a sliding window of each object's per-frame boxes, matched
//! by class and box overlap.
//!
//! The paper aggregates an object's clustered points over the last `T` frames and takes
//! the bird's-eye-view box of the union. Each frame's points are placed in the costmap
//! frame with that frame's odometry pose before they are stored, and the axis-aligned
//! box of a union is the union of the boxes, so a track keeps one box per frame of its
//! window instead of the points: the same box, in constant memory per frame.
//!
//! Each tick, an instance (one cluster of one mask) is matched to the live track of the
//! same class whose window box overlaps it most (intersection over union at least
//! `iou_threshold`), greedily from the largest overlap, each track and instance at most
//! once; an instance matching none starts a track with a new id. A track not seen for
//! `expire_after` ticks, or whose window holds no box any more, expires.
//!
//! Regions (road, grass, a construction zone) are ground that does not move, and the
//! camera stops seeing the part the robot drives onto or past: a region kept only for
//! `T` frames would vanish under the robot, so a region whose rule says "never enter" or
//! "slow down here" would stop applying exactly where it matters. A region's track
//! keeps `region_window` frames and expires after `region_expire_after` unseen ticks
//! (both 300, 30 s at 10 Hz, by default). This goes beyond the paper, which aggregates
//! every object over the same `T`; setting both to `window` and `expire_after` gives
//! the paper's behaviour.

use std::collections::VecDeque;

/// The tracker's settings.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TrackConfig {
    /// Frames aggregated per object, `T` (default 10).
    pub window: usize,
    /// Ticks without a detection after which a track expires (default 10).
    pub expire_after: usize,
    /// Least intersection over union of the BEV boxes for a match (default 0.1).
    pub iou_threshold: f64,
    /// Frames aggregated per region (default 300; `window` is the paper's behaviour).
    pub region_window: usize,
    /// Ticks without a detection after which a region's track expires (default 300).
    pub region_expire_after: usize,
}

impl Default for TrackConfig {
    fn default() -> Self {
        Self {
            window: 10,
            expire_after: 10,
            iou_threshold: 0.1,
            region_window: 300,
            region_expire_after: 300,
        }
    }
}

impl TrackConfig {
    /// The paper's tracking: regions are kept as long as any other object.
    pub fn paper() -> Self {
        let d = Self::default();
        Self {
            region_window: d.window,
            region_expire_after: d.expire_after,
            ..d
        }
    }

    /// `(window, expire_after)` of a track.
    fn horizon(&self, region: bool) -> (u64, u64) {
        match region {
            true => (self.region_window as u64, self.region_expire_after as u64),
            false => (self.window as u64, self.expire_after as u64),
        }
    }

    /// Checks that every value is usable.
    pub fn validate(&self) -> Result<(), String> {
        let spans = [
            self.window,
            self.expire_after,
            self.region_window,
            self.region_expire_after,
        ];
        if spans.contains(&0) {
            return Err("the aggregation windows and expiry times must be at least 1 frame".into());
        }
        if !(0.0..=1.0).contains(&self.iou_threshold) {
            return Err(format!(
                "iou_threshold must lie in [0, 1], found {}",
                self.iou_threshold
            ));
        }
        Ok(())
    }
}

/// One object instance found in one frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Instance {
    /// Class index (see [`crate::classes::Classes`]).
    pub class: usize,
    /// BEV box `[xmin, ymin, xmax, ymax]` in the costmap frame.
    pub bbox: [f64; 4],
    /// Points in the cluster.
    pub points: usize,
    /// The detection's score, if it had one.
    pub score: Option<f64>,
}

/// An object followed across frames.
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    /// Stable identity, from 1.
    pub id: u64,
    /// Class index.
    pub class: usize,
    /// Score of the latest detection.
    pub score: Option<f64>,
    /// Tick of the latest detection.
    pub last_seen: u64,
    /// Tick of the first detection.
    pub first_seen: u64,
    /// Whether the track is a region's (kept longer, see the module's documentation).
    pub region: bool,
    /// `(tick, box, points)` of each frame in the window that saw it.
    window: VecDeque<(u64, [f64; 4], usize)>,
    /// The union of the window's boxes, kept up to date by [`Tracker::update_with`] (a
    /// region's window holds up to hundreds of boxes, and matching reads it per pair).
    union: Option<[f64; 4]>,
}

impl Track {
    /// The BEV box of every point of the window, `None` when the window is empty.
    pub fn bbox(&self) -> Option<[f64; 4]> {
        self.union
    }

    /// Points aggregated over the window.
    pub fn points(&self) -> usize {
        self.window.iter().map(|&(_, _, n)| n).sum()
    }

    /// Frames of the window that saw the object.
    pub fn frames(&self) -> usize {
        self.window.len()
    }

    /// Recomputes the union after frames left the window.
    fn refresh(&mut self) {
        self.union = self.window.iter().map(|&(_, b, _)| b).reduce(union);
    }
}

/// What one update did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct TrackStats {
    /// Instances matched to an existing track.
    pub matched: usize,
    /// Tracks started.
    pub started: usize,
    /// Tracks expired.
    pub expired: usize,
}

/// The live tracks.
#[derive(Debug, Clone, Default)]
pub struct Tracker {
    config: TrackConfig,
    tracks: Vec<Track>,
    next_id: u64,
    pairs: Vec<(f64, usize, usize)>,
    used: Vec<bool>,
}

impl Tracker {
    /// A tracker with no tracks.
    pub fn new(config: TrackConfig) -> Self {
        Self {
            config,
            next_id: 1,
            ..Self::default()
        }
    }

    /// The live tracks, oldest first.
    pub fn tracks(&self) -> &[Track] {
        &self.tracks
    }

    /// Forgets every track (ids keep counting).
    pub fn clear(&mut self) {
        self.tracks.clear();
    }

    /// Adds tick `tick`'s instances (ticks must not decrease), every class tracked as
    /// an object (none as a region).
    pub fn update(&mut self, tick: u64, instances: &[Instance]) -> TrackStats {
        self.update_with(tick, instances, |_| false)
    }

    /// Adds tick `tick`'s instances (ticks must not decrease); `region(class)` says which
    /// classes are regions.
    pub fn update_with(&mut self, tick: u64, instances: &[Instance], region: impl Fn(usize) -> bool) -> TrackStats {
        for track in &mut self.tracks {
            let (window, _) = self.config.horizon(track.region);
            let oldest = tick.saturating_sub(window - 1);
            let before = track.window.len();
            while track.window.front().is_some_and(|&(t, _, _)| t < oldest) {
                track.window.pop_front();
            }
            if track.window.len() != before {
                track.refresh();
            }
        }
        let mut stats = TrackStats::default();
        let matched = self.match_instances(instances);
        for (instance, track) in instances.iter().zip(matched) {
            let entry = (tick, instance.bbox, instance.points);
            match track.and_then(|t| self.tracks.get_mut(t)) {
                Some(track) => {
                    track.window.push_back(entry);
                    track.union = Some(track.union.map_or(instance.bbox, |u| union(u, instance.bbox)));
                    track.last_seen = tick;
                    track.score = instance.score;
                    stats.matched += 1;
                }
                None => {
                    self.tracks.push(Track {
                        id: self.next_id,
                        class: instance.class,
                        score: instance.score,
                        last_seen: tick,
                        first_seen: tick,
                        region: region(instance.class),
                        window: VecDeque::from([entry]),
                        union: Some(instance.bbox),
                    });
                    self.next_id += 1;
                    stats.started += 1;
                }
            }
        }
        let before = self.tracks.len();
        let config = self.config;
        self.tracks
            .retain(|t| !t.window.is_empty() && tick - t.last_seen < config.horizon(t.region).1);
        stats.expired = before - self.tracks.len();
        stats
    }

    /// For each instance, the index of the track it continues.
    fn match_instances(&mut self, instances: &[Instance]) -> Vec<Option<usize>> {
        self.pairs.clear();
        for (i, instance) in instances.iter().enumerate() {
            for (t, track) in self.tracks.iter().enumerate() {
                let Some(bbox) = track.bbox().filter(|_| track.class == instance.class) else {
                    continue;
                };
                let overlap = iou(&bbox, &instance.bbox);
                if overlap >= self.config.iou_threshold && overlap > 0.0 {
                    self.pairs.push((overlap, i, t));
                }
            }
        }
        // Largest overlap first; ties by instance then track, so the result is deterministic.
        self.pairs
            .sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
        self.used.clear();
        self.used.resize(self.tracks.len(), false);
        let mut matched = vec![None; instances.len()];
        for &(_, i, t) in &self.pairs {
            let free = matched.get(i).is_some_and(Option::is_none) && !self.used.get(t).copied().unwrap_or(true);
            if free {
                matched[i] = Some(t);
                self.used[t] = true;
            }
        }
        matched
    }
}

/// The smallest box holding both.
pub fn union(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    [a[0].min(b[0]), a[1].min(b[1]), a[2].max(b[2]), a[3].max(b[3])]
}

/// Intersection over union of two boxes; two equal boxes without area overlap fully.
pub fn iou(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    let w = (a[2].min(b[2]) - a[0].max(b[0])).max(0.0);
    let h = (a[3].min(b[3]) - a[1].max(b[1])).max(0.0);
    let inter = w * h;
    let area = |r: &[f64; 4]| (r[2] - r[0]) * (r[3] - r[1]);
    let union = area(a) + area(b) - inter;
    if union > 0.0 {
        inter / union
    } else if a == b {
        1.0
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn instance(class: usize, bbox: [f64; 4]) -> Instance {
        Instance {
            class,
            bbox,
            points: 25,
            score: Some(0.9),
        }
    }

    #[test]
    fn iou_of_known_boxes() {
        assert_eq!(iou(&[0.0, 0.0, 2.0, 2.0], &[1.0, 0.0, 3.0, 2.0]), 2.0 / 6.0);
        assert_eq!(iou(&[0.0, 0.0, 1.0, 1.0], &[2.0, 2.0, 3.0, 3.0]), 0.0);
        assert_eq!(iou(&[1.0, 1.0, 1.0, 1.0], &[1.0, 1.0, 1.0, 1.0]), 1.0);
    }

    #[test]
    fn a_parked_car_keeps_its_id_and_its_window_box() {
        let mut tracker = Tracker::new(TrackConfig {
            window: 3,
            expire_after: 2,
            iou_threshold: 0.1,
            ..TrackConfig::default()
        });
        tracker.update(0, &[instance(0, [0.0, 0.0, 2.0, 1.0])]);
        tracker.update(
            1,
            &[instance(0, [0.5, 0.0, 2.5, 1.0]), instance(1, [0.5, 0.0, 2.5, 1.0])],
        );
        assert_eq!(tracker.tracks().len(), 2, "another class starts its own track");
        let car = &tracker.tracks()[0];
        assert_eq!((car.id, car.frames()), (1, 2));
        assert_eq!(car.bbox(), Some([0.0, 0.0, 2.5, 1.0]));
        tracker.update(2, &[instance(0, [1.0, 0.0, 3.0, 1.0])]);
        tracker.update(3, &[instance(0, [1.0, 0.0, 3.0, 1.0])]);
        let car = &tracker.tracks()[0];
        assert_eq!(car.id, 1);
        assert_eq!(car.bbox(), Some([0.5, 0.0, 3.0, 1.0]), "frame 0 left the window");
        // The other class was last seen at tick 1 and expires at tick 3.
        assert_eq!(tracker.tracks().len(), 1);
        let stats = tracker.update(5, &[]);
        assert_eq!(stats.expired, 1);
        assert!(tracker.tracks().is_empty());
    }

    #[test]
    fn a_region_out_of_view_is_kept_longer_than_an_object() {
        let config = TrackConfig {
            window: 2,
            expire_after: 2,
            region_window: 5,
            region_expire_after: 5,
            ..TrackConfig::default()
        };
        let mut tracker = Tracker::new(config);
        // Class 0 is a region (a lawn), class 1 an object (a bin); both seen at ticks 0 and 1.
        let seen = [instance(0, [0.0, 0.0, 4.0, 2.0]), instance(1, [5.0, 0.0, 6.0, 1.0])];
        let region = |class| class == 0;
        tracker.update_with(0, &seen, region);
        tracker.update_with(1, &[instance(0, [2.0, 0.0, 6.0, 2.0]), seen[1]], region);
        tracker.update_with(3, &[], region);
        let kept: Vec<(usize, Option<[f64; 4]>)> = tracker.tracks().iter().map(|t| (t.class, t.bbox())).collect();
        assert_eq!(
            kept,
            [(0, Some([0.0, 0.0, 6.0, 2.0]))],
            "the bin expired, the lawn did not"
        );
        tracker.update_with(5, &[], region);
        assert_eq!(
            tracker.tracks()[0].bbox(),
            Some([2.0, 0.0, 6.0, 2.0]),
            "tick 0 left the window"
        );
        tracker.update_with(6, &[], region);
        assert!(tracker.tracks().is_empty(), "unseen for five ticks");
        // The paper's tracking treats the lawn like the bin.
        let mut paper = Tracker::new(TrackConfig::paper());
        paper.update_with(0, &seen, region);
        paper.update_with(10, &[], region);
        assert!(paper.tracks().is_empty());
    }

    #[test]
    fn two_cars_side_by_side_stay_two_tracks() {
        let mut tracker = Tracker::new(TrackConfig::default());
        let cars = [instance(0, [0.0, 0.0, 4.0, 2.0]), instance(0, [0.0, 3.0, 4.0, 5.0])];
        tracker.update(0, &cars);
        let stats = tracker.update(1, &cars);
        assert_eq!(
            stats,
            TrackStats {
                matched: 2,
                started: 0,
                expired: 0
            }
        );
        let ids: Vec<u64> = tracker.tracks().iter().map(|t| t.id).collect();
        assert_eq!(ids, [1, 2]);
    }
}
