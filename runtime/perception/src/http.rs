//! A Grounded-SAM-2 service over HTTP (feature `http`).
//!
//! The protocol: `POST <url>?prompt=<prompt>[&box_threshold=..][&text_threshold=..]`
//! with the encoded image as the body and its media type as `Content-Type`; the answer
//! is a Grounded-SAM-2 result (see [`crate::segment::read_gsam2`]). A server wraps the
//! Grounded-SAM-2 demo's predict-and-dump code in one handler; the crate's README shows
//! the exchange.

use crate::segment::{read_gsam2, Detection, EncodedImage, SegmentError, Segmenter};
use std::time::Duration;

/// A client of a Grounded-SAM-2 HTTP service.
#[derive(Debug, Clone)]
pub struct GroundedSam2Http {
    url: String,
    client: reqwest::blocking::Client,
    /// Grounding DINO's box threshold, sent when set.
    pub box_threshold: Option<f64>,
    /// Grounding DINO's text threshold, sent when set.
    pub text_threshold: Option<f64>,
}

impl GroundedSam2Http {
    /// A client of the service at `url`, giving up on a request after `timeout`.
    pub fn new(url: &str, timeout: Duration) -> Result<Self, SegmentError> {
        let client = reqwest::blocking::Client::builder()
            .timeout(timeout)
            .build()
            .map_err(|e| SegmentError::Transport(e.to_string()))?;
        Ok(Self {
            url: url.to_string(),
            client,
            box_threshold: None,
            text_threshold: None,
        })
    }
}

impl Segmenter for GroundedSam2Http {
    fn segment(&mut self, image: &EncodedImage, prompt: &str) -> Result<Vec<Detection>, SegmentError> {
        let mut query = vec![("prompt", prompt.to_string())];
        for (name, value) in [
            ("box_threshold", self.box_threshold),
            ("text_threshold", self.text_threshold),
        ] {
            if let Some(v) = value {
                query.push((name, v.to_string()));
            }
        }
        let response = self
            .client
            .post(&self.url)
            .query(&query)
            .header(reqwest::header::CONTENT_TYPE, &image.media_type)
            .body(image.bytes.clone())
            .send()
            .map_err(|e| SegmentError::Transport(e.to_string()))?;
        let status = response.status();
        let body = response.text().map_err(|e| SegmentError::Transport(e.to_string()))?;
        if !status.is_success() {
            return Err(SegmentError::Status {
                code: status.as_u16(),
                body: body.chars().take(200).collect(),
            });
        }
        read_gsam2(&body).map_err(SegmentError::Response)
    }
}
