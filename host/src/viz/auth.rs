//! Who may use the visualisation server: the token, the `Host` and the `Origin` of each
//! request, checked once for every route by the [`Authorised`] extractor.
//!
//! Guarantees (see [`super`] for the policy): with a token, every API and WebSocket request
//! must carry it (`Authorization: Bearer TOKEN` or `?token=TOKEN`), compared in time that does
//! not depend on how much of it is right; without one, the `Host` must be a loopback name of
//! this server; a request with an `Origin` must come from the page itself or an allowed origin.
//! A refused request gets a JSON error reply (401 for the token, 403 for Host or Origin), is
//! logged on stderr as `viz: WHAT from PEER refused: REASON` (at most
//! [`REFUSAL_LINES_PER_S`] lines a second, the rest counted in the next line), and reaches no
//! handler. The `Bearer` scheme is matched case-insensitively.
//!
//! Why an extractor, not a layer over the router: a layer answers before the router and the
//! handler's other extractors, so a refused request to a known path by the wrong method (405)
//! or a malformed WebSocket upgrade (400) would become 401/403. As the last extractor of each
//! handler the check runs exactly where the handlers' own prologue did, and every status code
//! stays as it was.

use std::marker::PhantomData;
use std::net::SocketAddr;
use std::sync::Arc;

use axum::extract::{ConnectInfo, FromRef, FromRequestParts};
use axum::http::request::Parts;
use axum::http::{header, HeaderMap, StatusCode};
use axum::response::{IntoResponse, Response};

use super::config::VizConfig;
use super::outgoing::{json_response, reply_json};
use super::request::RequestError;

/// The authority (`host[:port]`) of an origin `scheme://authority`, or `None` if it is not one.
pub(crate) fn origin_authority(origin: &str) -> Option<&str> {
    let rest = origin
        .strip_prefix("http://")
        .or_else(|| origin.strip_prefix("https://"))?;
    let ok = !rest.is_empty()
        && rest
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b".-:[]_".contains(&b));
    ok.then_some(rest)
}

/// Who may do what, fixed at start.
pub(crate) struct Settings {
    token: Option<String>,
    allowed_origins: Vec<String>,
    /// `Host` values that name this server on loopback.
    loopback_hosts: Vec<String>,
    /// The log lines of refused requests, rate-limited.
    refusals: RefusalLog,
}

/// Why a request was refused before it was read.
#[derive(Debug, PartialEq, Eq)]
enum Refusal {
    Token,
    Origin(String),
    Host(String),
}

impl Refusal {
    fn status(&self) -> StatusCode {
        match self {
            Refusal::Token => StatusCode::UNAUTHORIZED,
            Refusal::Origin(_) | Refusal::Host(_) => StatusCode::FORBIDDEN,
        }
    }

    fn reason(&self) -> String {
        match self {
            Refusal::Token => "missing or wrong token".into(),
            Refusal::Origin(o) => format!("origin {o:?} not allowed"),
            Refusal::Host(h) => format!("host {h:?} is not this server's loopback name"),
        }
    }

    /// The reply to the refused request `what` from `peer`, logged unless `log` has had its
    /// share of lines this second.
    fn response(&self, what: &str, peer: SocketAddr, log: &RefusalLog) -> Response {
        let reason = self.reason();
        match log.admit(std::time::Instant::now()) {
            Admit::Line { suppressed: 0 } => eprintln!("viz: {what} from {peer} refused: {reason}"),
            Admit::Line { suppressed } => eprintln!(
                "viz: {what} from {peer} refused: {reason} ({suppressed} more refusals not logged)"
            ),
            Admit::Quiet => {}
        }
        let body = reply_json(None, Err(&RequestError::Invalid(reason)));
        json_response(self.status(), body)
    }
}

/// Most refusal lines the log gets in a second: a client that floods the server with bad
/// requests must not flood stderr (or the disk behind it) too.
pub(crate) const REFUSAL_LINES_PER_S: u32 = 10;

/// Whether a refusal gets its log line.
#[derive(Debug, PartialEq, Eq)]
enum Admit {
    /// Logged, with the count of refusals not logged since the last line.
    Line { suppressed: u64 },
    /// Not logged (counted for the next line).
    Quiet,
}

/// The refusals' log budget: [`REFUSAL_LINES_PER_S`] lines in each second from the first.
#[derive(Default)]
struct RefusalLog {
    window: std::sync::Mutex<Option<RefusalWindow>>,
}

struct RefusalWindow {
    start: std::time::Instant,
    lines: u32,
    suppressed: u64,
}

impl RefusalLog {
    fn admit(&self, now: std::time::Instant) -> Admit {
        let mut guard = self
            .window
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let window = guard.get_or_insert(RefusalWindow {
            start: now,
            lines: 0,
            suppressed: 0,
        });
        if now.duration_since(window.start) >= std::time::Duration::from_secs(1) {
            window.start = now;
            window.lines = 0;
        }
        if window.lines < REFUSAL_LINES_PER_S {
            window.lines += 1;
            Admit::Line {
                suppressed: std::mem::take(&mut window.suppressed),
            }
        } else {
            window.suppressed += 1;
            Admit::Quiet
        }
    }
}

/// Compares without returning early, so the time taken does not tell how much of a guessed
/// token was right.
fn same_secret(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    let diff = a
        .iter()
        .zip(b.iter())
        .fold(a.len() ^ b.len(), |acc, (x, y)| acc | usize::from(x ^ y));
    diff == 0
}

/// The token of an `Authorization: Bearer TOKEN` header; the scheme's name is
/// case-insensitive (RFC 9110, 11.1), so `bearer` and `BEARER` are the same scheme.
fn bearer_token(value: &str) -> Option<&str> {
    let (scheme, token) = value.split_once(' ')?;
    scheme
        .eq_ignore_ascii_case("bearer")
        .then(|| token.trim_start_matches(' '))
}

fn query_token(query: Option<&str>) -> Option<&str> {
    query?
        .split('&')
        .find_map(|pair| pair.strip_prefix("token="))
}

impl Settings {
    pub(crate) fn new(config: &VizConfig, token: Option<String>, local: SocketAddr) -> Settings {
        let port = local.port();
        let mut loopback_hosts = vec![
            format!("127.0.0.1:{port}"),
            format!("localhost:{port}"),
            format!("[::1]:{port}"),
        ];
        if local.ip().is_loopback() {
            loopback_hosts.push(local.to_string());
        }
        Settings {
            token,
            allowed_origins: config
                .allowed_origins
                .iter()
                .map(|o| o.to_ascii_lowercase())
                .collect(),
            loopback_hosts,
            refusals: RefusalLog::default(),
        }
    }

    /// Checks a request. `api` requests (everything but the front end's files) need the token.
    fn authorise(
        &self,
        headers: &HeaderMap,
        query: Option<&str>,
        api: bool,
    ) -> Result<(), Refusal> {
        let host = headers
            .get(header::HOST)
            .and_then(|h| h.to_str().ok())
            .unwrap_or("")
            .to_ascii_lowercase();
        match &self.token {
            Some(token) if api => {
                let bearer = headers
                    .get(header::AUTHORIZATION)
                    .and_then(|h| h.to_str().ok())
                    .and_then(bearer_token);
                let presented = bearer.or_else(|| query_token(query)).unwrap_or("");
                if !same_secret(presented, token) {
                    return Err(Refusal::Token);
                }
            }
            Some(_) => {}
            None => {
                if !self.loopback_hosts.contains(&host) {
                    return Err(Refusal::Host(host));
                }
            }
        }
        if let Some(origin) = headers.get(header::ORIGIN) {
            let origin = origin.to_str().unwrap_or("").to_ascii_lowercase();
            let same = origin_authority(&origin) == Some(host.as_str());
            if !(same || self.allowed_origins.contains(&origin)) {
                return Err(Refusal::Origin(origin));
            }
        }
        Ok(())
    }
}

/// What a route's requests must show, and what the log calls them.
pub(crate) trait Gate {
    /// The route as the log names a refused request to it.
    const WHAT: &'static str;
    /// Whether the token is needed (the API), or only the Host and Origin checks (the front
    /// end's files).
    const API: bool;
}

/// A request that passed its route's [`Gate`]; refused requests get their reply from here.
pub(crate) struct Authorised<G> {
    /// The client's address.
    pub(crate) peer: SocketAddr,
    gate: PhantomData<G>,
}

impl<S, G> FromRequestParts<S> for Authorised<G>
where
    Arc<Settings>: FromRef<S>,
    S: Send + Sync,
    G: Gate,
{
    type Rejection = Response;

    async fn from_request_parts(parts: &mut Parts, state: &S) -> Result<Self, Response> {
        let ConnectInfo(peer) = ConnectInfo::<SocketAddr>::from_request_parts(parts, state)
            .await
            .map_err(IntoResponse::into_response)?;
        let settings = Arc::<Settings>::from_ref(state);
        match settings.authorise(&parts.headers, parts.uri.query(), G::API) {
            Ok(()) => Ok(Self {
                peer,
                gate: PhantomData,
            }),
            Err(refusal) => Err(refusal.response(G::WHAT, peer, &settings.refusals)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use axum::http::HeaderValue;

    fn settings(token: Option<&str>, origins: &[&str]) -> Settings {
        let config = VizConfig {
            allowed_origins: origins.iter().map(|s| s.to_string()).collect(),
            ..VizConfig::default()
        };
        Settings::new(
            &config,
            token.map(String::from),
            "127.0.0.1:8080".parse().unwrap(),
        )
    }

    fn headers(pairs: &[(header::HeaderName, &str)]) -> HeaderMap {
        let mut h = HeaderMap::new();
        for (k, v) in pairs {
            h.insert(k, HeaderValue::from_str(v).unwrap());
        }
        h
    }

    #[test]
    fn a_bearer_scheme_in_another_case_is_accepted() {
        let s = settings(Some("s3cret"), &[]);
        for value in [
            "Bearer s3cret",
            "bearer s3cret",
            "BEARER s3cret",
            "bEaReR  s3cret",
        ] {
            let h = headers(&[
                (header::HOST, "127.0.0.1:8080"),
                (header::AUTHORIZATION, value),
            ]);
            assert_eq!(s.authorise(&h, None, true), Ok(()), "{value}");
        }
        let h = headers(&[(header::AUTHORIZATION, "Basic s3cret")]);
        assert_eq!(s.authorise(&h, None, true), Err(Refusal::Token));
    }

    #[test]
    fn refused_requests_log_at_most_ten_lines_a_second() {
        let log = RefusalLog::default();
        let start = std::time::Instant::now();
        for _ in 0..REFUSAL_LINES_PER_S {
            assert_eq!(log.admit(start), Admit::Line { suppressed: 0 });
        }
        for _ in 0..500 {
            assert_eq!(log.admit(start), Admit::Quiet);
        }
        let later = start + std::time::Duration::from_millis(1001);
        assert_eq!(log.admit(later), Admit::Line { suppressed: 500 });
        assert_eq!(log.admit(later), Admit::Line { suppressed: 0 });
    }

    #[test]
    fn loopback_without_token_checks_host_and_origin() {
        let s = settings(None, &["http://supervisor:9000"]);
        let host = (header::HOST, "127.0.0.1:8080");
        assert_eq!(
            s.authorise(&headers(std::slice::from_ref(&host)), None, true),
            Ok(())
        );
        let page = (header::ORIGIN, "http://127.0.0.1:8080");
        assert_eq!(
            s.authorise(&headers(&[host.clone(), page]), None, true),
            Ok(())
        );
        let listed = (header::ORIGIN, "http://supervisor:9000");
        assert_eq!(
            s.authorise(&headers(&[host.clone(), listed]), None, true),
            Ok(())
        );
        let evil = (header::ORIGIN, "http://evil.example");
        assert!(matches!(
            s.authorise(&headers(&[host, evil]), None, true),
            Err(Refusal::Origin(_))
        ));
        // DNS rebinding: the attacker's name resolves to 127.0.0.1; Origin and Host agree.
        let rebound = [
            (header::HOST, "evil.example:8080"),
            (header::ORIGIN, "http://evil.example:8080"),
        ];
        assert!(matches!(
            s.authorise(&headers(&rebound), None, false),
            Err(Refusal::Host(_))
        ));
    }

    #[test]
    fn with_a_token_the_api_needs_it_and_files_do_not() {
        let s = settings(Some("s3cret"), &[]);
        let host = (header::HOST, "10.1.2.3:8080");
        assert_eq!(
            s.authorise(&headers(std::slice::from_ref(&host)), None, false),
            Ok(())
        );
        assert_eq!(
            s.authorise(&headers(std::slice::from_ref(&host)), None, true),
            Err(Refusal::Token)
        );
        assert_eq!(
            s.authorise(
                &headers(std::slice::from_ref(&host)),
                Some("token=s3cre"),
                true
            ),
            Err(Refusal::Token)
        );
        assert_eq!(
            s.authorise(
                &headers(std::slice::from_ref(&host)),
                Some("a=1&token=s3cret"),
                true
            ),
            Ok(())
        );
        let bearer = (header::AUTHORIZATION, "Bearer s3cret");
        assert_eq!(
            s.authorise(&headers(&[host.clone(), bearer.clone()]), None, true),
            Ok(())
        );
        let evil = (header::ORIGIN, "http://evil.example");
        assert!(matches!(
            s.authorise(&headers(&[host, bearer, evil]), None, true),
            Err(Refusal::Origin(_))
        ));
    }

    #[test]
    fn secrets_compare_whole() {
        assert!(same_secret("abc", "abc"));
        assert!(!same_secret("abc", "abd"));
        assert!(!same_secret("abc", "abcd"));
        assert!(!same_secret("", "a"));
        assert_eq!(origin_authority("http://h:1"), Some("h:1"));
        assert_eq!(origin_authority("ftp://h"), None);
        assert_eq!(origin_authority("http://h/x"), None);
    }
}
