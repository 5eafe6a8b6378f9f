//! The HTTP side: one POST with a read timeout, a total deadline and a size cap; retries
//! with exponential backoff and jitter on 429, 5xx and timeouts, and `Retry-After`; the
//! file's time budget and the circuit breaker; redirects only within the origin.

use super::config::{LlmConfig, RetryPolicy};
use std::time::{Duration, Instant, SystemTime};

/// A response as received: status, the headers worth keeping, the body.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Exchange {
    /// HTTP status.
    pub status: u16,
    /// `content-type`, `retry-after` and `location`, lower-case names.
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
    /// Connecting took too long, or the server was silent for longer than the read timeout.
    Timeout(String),
    /// The response was not complete within the request deadline (a server that drips).
    Deadline(Duration),
    /// The file's time budget ran out; what was going on then.
    Budget(String),
    /// The body is larger than the cap.
    TooLarge(usize),
    /// The request could not be built (such as an invalid header value).
    Request(String),
}

/// Headers kept in records.
const KEPT_HEADERS: [&str; 3] = ["content-type", "retry-after", "location"];

/// Redirects followed within the server's origin, at most.
pub const MAX_REDIRECTS: usize = 5;

/// The time limits of a request: each attempt's deadline and the end of the file's budget.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// Total time of one attempt.
    pub request: Duration,
    /// When the file's time budget ends, if it has one.
    pub file_end: Option<Instant>,
}

impl Limits {
    /// Returns whether the file's budget is spent.
    pub fn budget_spent(&self) -> bool {
        self.file_end.is_some_and(|end| Instant::now() >= end)
    }
}

/// Counts consecutive failed attempts of one server; open, it stops all requests.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Breaker {
    threshold: u32,
    failures: u32,
}

impl Breaker {
    /// Creates a closed breaker that opens after `threshold` consecutive failures (0: never).
    pub fn new(threshold: u32) -> Breaker {
        Breaker { threshold, failures: 0 }
    }

    /// Counts a failed attempt (429, 5xx, timeout, deadline).
    pub fn failure(&mut self) {
        self.failures = self.failures.saturating_add(1);
    }

    /// Resets the count: the server answered.
    pub fn success(&mut self) {
        self.failures = 0;
    }

    /// Returns whether no more requests may be sent.
    pub fn is_open(&self) -> bool {
        self.threshold > 0 && self.failures >= self.threshold
    }

    /// Returns the consecutive failures so far.
    pub fn failures(&self) -> u32 {
        self.failures
    }
}

/// An HTTP client for one endpoint (async reqwest on a runtime of its own, so that the
/// read timeout and the total deadline are separate limits).
pub struct Http {
    runtime: tokio::runtime::Runtime,
    client: reqwest::Client,
    endpoint: String,
    secret: Option<String>,
    max_bytes: usize,
}

impl Http {
    /// Builds a client with the configured timeouts (rustls; loopback URLs bypass any
    /// proxy; redirects are followed only within the endpoint's origin).
    pub fn new(config: &LlmConfig) -> Result<Http, String> {
        let mut builder = reqwest::Client::builder();
        if is_loopback(&config.base_url) {
            builder = builder.no_proxy();
        }
        let client = builder
            .connect_timeout(config.connect_timeout)
            .read_timeout(config.read_timeout)
            .redirect(reqwest::redirect::Policy::custom(same_origin_only))
            .user_agent(concat!("normc/", env!("CARGO_PKG_VERSION")))
            .build()
            .map_err(|e| error_chain(&e))?;
        let runtime = tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .map_err(|e| format!("cannot start the HTTP runtime: {e}"))?;
        Ok(Http {
            runtime,
            client,
            endpoint: config.endpoint(),
            secret: config.api_key.as_ref().map(|k| k.secret().to_string()),
            max_bytes: config.max_response_bytes,
        })
    }

    /// Posts a JSON body once; the attempt ends at its deadline or the file's, whichever is first.
    pub fn post(&self, body: &serde_json::Value, limits: &Limits) -> Result<Exchange, Fault> {
        let now = Instant::now();
        let request_end = now + limits.request;
        let (end, file_binds) = match limits.file_end {
            Some(file_end) if file_end <= request_end => (file_end, true),
            _ => (request_end, false),
        };
        let over = || {
            if file_binds {
                Fault::Budget("waiting for an answer".into())
            } else {
                Fault::Deadline(limits.request)
            }
        };
        let remaining = end.saturating_duration_since(now);
        if remaining.is_zero() {
            return Err(over());
        }
        // The timer is made inside the runtime, which it needs.
        let attempt = async { tokio::time::timeout(remaining, self.exchange(body)).await };
        match self.runtime.block_on(attempt) {
            Ok(result) => result,
            Err(_elapsed) => Err(over()),
        }
    }

    async fn exchange(&self, body: &serde_json::Value) -> Result<Exchange, Fault> {
        let mut request = self.client.post(&self.endpoint).json(body);
        if let Some(secret) = &self.secret {
            request = request.bearer_auth(secret);
        }
        let mut response = request.send().await.map_err(|e| fault_of(&e))?;
        let status = response.status().as_u16();
        let headers = kept_headers(response.headers());
        if response.content_length().is_some_and(|n| n > self.max_bytes as u64) {
            return Err(Fault::TooLarge(self.max_bytes));
        }
        let mut bytes = Vec::new();
        loop {
            match response.chunk().await {
                Ok(Some(chunk)) if bytes.len() + chunk.len() > self.max_bytes => {
                    return Err(Fault::TooLarge(self.max_bytes))
                }
                Ok(Some(chunk)) => bytes.extend_from_slice(&chunk),
                Ok(None) => break,
                Err(e) if is_timeout(&e) => {
                    return Err(Fault::Timeout(format!("reading the response: {}", error_chain(&e))))
                }
                Err(e) => return Err(Fault::Connect(format!("reading the response: {}", error_chain(&e)))),
            }
        }
        let body = String::from_utf8_lossy(&bytes).into_owned();
        Ok(Exchange { status, headers, body })
    }

    /// Posts with retries on 429, 5xx and timeouts; `sleep` waits between attempts.
    ///
    /// A response not complete within the request deadline is not retried (a server that
    /// drips would only drip again). Every failed attempt counts on the breaker and every
    /// answer resets it; once it is open no retry is made. A retry whose wait would end
    /// after the file's budget is not waited for.
    pub fn post_with_retries(
        &self,
        body: &serde_json::Value,
        policy: &RetryPolicy,
        limits: &Limits,
        breaker: &mut Breaker,
        sleep: &mut dyn FnMut(Duration),
    ) -> Result<Exchange, Fault> {
        let mut attempt = 0;
        loop {
            if limits.budget_spent() {
                return Err(Fault::Budget("before sending the request".into()));
            }
            let result = self.post(body, limits);
            let (retry_after, what) = match &result {
                Ok(ex) if retryable(ex.status) => {
                    breaker.failure();
                    let wait = ex.header("retry-after").and_then(parse_retry_after);
                    (wait, format!("HTTP {}", ex.status))
                }
                Err(Fault::Timeout(_)) => {
                    breaker.failure();
                    (None, "a timeout".to_string())
                }
                Err(Fault::Deadline(_)) => {
                    breaker.failure();
                    return result;
                }
                Ok(_) => {
                    breaker.success();
                    return result;
                }
                Err(_) => return result,
            };
            if attempt >= policy.max_retries || breaker.is_open() {
                return result;
            }
            let delay = retry_delay(policy, attempt, retry_after);
            if limits.file_end.is_some_and(|end| Instant::now() + delay >= end) {
                let wait = delay.as_secs_f64();
                return Err(Fault::Budget(format!("the retry after {what} was due in {wait:.1} s")));
            }
            sleep(delay);
            attempt += 1;
        }
    }
}

/// Follows a redirect only to the origin (scheme, host, port) of the first request, and
/// at most [`MAX_REDIRECTS`] times; otherwise the 3xx response itself is returned.
fn same_origin_only(attempt: reqwest::redirect::Attempt<'_>) -> reqwest::redirect::Action {
    let same = attempt
        .previous()
        .first()
        .is_some_and(|first| first.origin() == attempt.url().origin());
    if same && attempt.previous().len() <= MAX_REDIRECTS {
        attempt.follow()
    } else {
        attempt.stop()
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
            let value = map.get(*name)?;
            let text = String::from_utf8_lossy(value.as_bytes()).into_owned();
            Some((name.to_string(), text))
        })
        .collect()
}

fn is_timeout(error: &reqwest::Error) -> bool {
    error.is_timeout() || is_timeout_text(&error_chain(error))
}

fn is_timeout_text(text: &str) -> bool {
    let lower = text.to_lowercase();
    lower.contains("timed out") || lower.contains("timeout")
}

fn fault_of(error: &reqwest::Error) -> Fault {
    let text = error_chain(error);
    if error.is_builder() {
        Fault::Request(text)
    } else if is_timeout(error) {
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
