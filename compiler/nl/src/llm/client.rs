//! The HTTP side: one POST with timeouts and a size cap, retries with exponential
//! backoff and jitter on 429, 5xx and timeouts, and `Retry-After`.

use super::config::{LlmConfig, RetryPolicy};
use std::io::Read as _;
use std::time::{Duration, SystemTime};

/// A response as received: status, the headers worth keeping, the body.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Exchange {
    /// HTTP status.
    pub status: u16,
    /// `content-type` and `retry-after`, lower-case names.
    pub headers: Vec<(String, String)>,
    /// The body, decoded as UTF-8 (invalid bytes replaced).
    pub body: String,
}

impl Exchange {
    /// Returns a header's value by lower-case name.
    pub fn header(&self, name: &str) -> Option<&str> {
        self.headers.iter().find(|(k, _)| k == name).map(|(_, v)| v.as_str())
    }
}

/// Why no response came back.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Fault {
    /// The connection could not be made or broke.
    Connect(String),
    /// Connecting or reading took longer than allowed.
    Timeout(String),
    /// The body is larger than the cap.
    TooLarge(usize),
}

/// Headers kept in records.
const KEPT_HEADERS: [&str; 2] = ["content-type", "retry-after"];

/// A blocking HTTP client for one endpoint.
pub struct Http {
    client: reqwest::blocking::Client,
    endpoint: String,
    secret: Option<String>,
    max_bytes: usize,
}

impl Http {
    /// Builds a client with the configured timeouts (rustls; loopback URLs bypass any proxy).
    pub fn new(config: &LlmConfig) -> Result<Http, String> {
        let mut builder = reqwest::blocking::Client::builder();
        if is_loopback(&config.base_url) {
            builder = builder.no_proxy();
        }
        let client = builder
            .connect_timeout(config.connect_timeout)
            .timeout(config.read_timeout)
            .user_agent(concat!("normc/", env!("CARGO_PKG_VERSION")))
            .build()
            .map_err(|e| e.to_string())?;
        Ok(Http {
            client,
            endpoint: config.endpoint(),
            secret: config.api_key.as_ref().map(|k| k.secret().to_string()),
            max_bytes: config.max_response_bytes,
        })
    }

    /// Posts a JSON body once.
    pub fn post(&self, body: &serde_json::Value) -> Result<Exchange, Fault> {
        let mut request = self.client.post(&self.endpoint).json(body);
        if let Some(secret) = &self.secret {
            request = request.bearer_auth(secret);
        }
        let response = request.send().map_err(|e| fault_of(&e))?;
        let status = response.status().as_u16();
        let headers = kept_headers(response.headers());
        if response.content_length().is_some_and(|n| n > self.max_bytes as u64) {
            return Err(Fault::TooLarge(self.max_bytes));
        }
        let body = read_limited(response, self.max_bytes)?;
        Ok(Exchange { status, headers, body })
    }

    /// Posts with retries on 429, 5xx and timeouts; `sleep` waits between attempts.
    pub fn post_with_retries(
        &self,
        body: &serde_json::Value,
        policy: &RetryPolicy,
        sleep: &mut dyn FnMut(Duration),
    ) -> Result<Exchange, Fault> {
        let mut attempt = 0;
        loop {
            let result = self.post(body);
            let retry_after = match &result {
                Ok(ex) if retryable(ex.status) => ex.header("retry-after").and_then(parse_retry_after),
                Err(Fault::Timeout(_)) => None,
                _ => return result,
            };
            if attempt >= policy.max_retries {
                return result;
            }
            sleep(retry_delay(policy, attempt, retry_after));
            attempt += 1;
        }
    }
}

/// Returns whether a URL names this machine (such requests never go through a proxy).
pub fn is_loopback(url: &str) -> bool {
    let host = reqwest::Url::parse(url)
        .ok()
        .and_then(|u| u.host_str().map(str::to_string));
    host.is_some_and(|h| h == "localhost" || h == "[::1]" || h.starts_with("127."))
}

fn kept_headers(map: &reqwest::header::HeaderMap) -> Vec<(String, String)> {
    KEPT_HEADERS
        .iter()
        .filter_map(|name| {
            let value = map.get(*name)?.to_str().ok()?;
            Some((name.to_string(), value.to_string()))
        })
        .collect()
}

fn read_limited(response: reqwest::blocking::Response, max: usize) -> Result<String, Fault> {
    let mut bytes = Vec::new();
    let limit = u64::try_from(max).unwrap_or(u64::MAX).saturating_add(1);
    match response.take(limit).read_to_end(&mut bytes) {
        Ok(_) if bytes.len() > max => Err(Fault::TooLarge(max)),
        Ok(_) => Ok(String::from_utf8_lossy(&bytes).into_owned()),
        Err(e) if io_timed_out(&e) => Err(Fault::Timeout(format!("reading the response: {}", error_chain(&e)))),
        Err(e) => Err(Fault::Connect(format!("reading the response: {}", error_chain(&e)))),
    }
}

/// Returns whether reading a body failed because the read timeout passed.
fn io_timed_out(error: &std::io::Error) -> bool {
    let reqwest_timeout = error
        .get_ref()
        .and_then(|inner| inner.downcast_ref::<reqwest::Error>())
        .is_some_and(reqwest::Error::is_timeout);
    reqwest_timeout || error.kind() == std::io::ErrorKind::TimedOut || is_timeout_text(&error_chain(error))
}

fn is_timeout_text(text: &str) -> bool {
    let lower = text.to_lowercase();
    lower.contains("timed out") || lower.contains("timeout")
}

fn fault_of(error: &reqwest::Error) -> Fault {
    let text = error_chain(error);
    if error.is_timeout() || is_timeout_text(&text) {
        Fault::Timeout(text)
    } else {
        Fault::Connect(text)
    }
}

/// Returns an error with its causes, `a: b: c`.
fn error_chain(error: &dyn std::error::Error) -> String {
    let mut text = error.to_string();
    let mut source = error.source();
    while let Some(cause) = source {
        let more = cause.to_string();
        if !text.contains(&more) {
            text.push_str(": ");
            text.push_str(&more);
        }
        source = cause.source();
    }
    text
}

/// Returns whether a status is worth retrying: 429 and 5xx.
pub fn retryable(status: u16) -> bool {
    status == 429 || (500..600).contains(&status)
}

/// Parses `Retry-After`: delta seconds or an HTTP date.
pub fn parse_retry_after(value: &str) -> Option<Duration> {
    let value = value.trim();
    if let Ok(secs) = value.parse::<f64>() {
        return (secs.is_finite() && secs >= 0.0).then(|| Duration::from_secs_f64(secs.min(86_400.0)));
    }
    let when = httpdate::parse_http_date(value).ok()?;
    Some(when.duration_since(SystemTime::now()).unwrap_or(Duration::ZERO))
}

/// Returns the wait before retry `attempt` (0-based): the server's `Retry-After` capped,
/// else exponential backoff with jitter in [d/2, d].
pub fn retry_delay(policy: &RetryPolicy, attempt: u32, retry_after: Option<Duration>) -> Duration {
    if let Some(wait) = retry_after {
        return wait.min(policy.retry_after_cap);
    }
    let factor = 2u32.saturating_pow(attempt.min(16));
    let full = policy.base_delay.saturating_mul(factor).min(policy.max_delay);
    full / 2 + full.mul_f64(fastrand::f64() / 2.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn retry_after_takes_seconds_and_dates() {
        assert_eq!(parse_retry_after("3"), Some(Duration::from_secs(3)));
        let later = SystemTime::now() + Duration::from_secs(120);
        let date = httpdate::fmt_http_date(later);
        let wait = parse_retry_after(&date).unwrap();
        assert!(wait > Duration::from_secs(100) && wait <= Duration::from_secs(120));
        assert_eq!(parse_retry_after("soon"), None);
    }

    #[test]
    fn delays_grow_with_jitter_and_respect_caps() {
        let p = RetryPolicy::default();
        for attempt in 0..6 {
            let full = p.base_delay.saturating_mul(1 << attempt).min(p.max_delay);
            let d = retry_delay(&p, attempt, None);
            assert!(d >= full / 2 && d <= full, "{attempt}: {d:?}");
        }
        assert_eq!(
            retry_delay(&p, 0, Some(Duration::from_secs(600))),
            Duration::from_secs(60)
        );
        assert_eq!(retry_delay(&p, 0, Some(Duration::from_secs(2))), Duration::from_secs(2));
    }

    #[test]
    fn only_rate_limits_and_server_errors_are_retried() {
        assert!(retryable(429) && retryable(500) && retryable(503));
        assert!(!retryable(400) && !retryable(401) && !retryable(200));
    }
}
