//! What the server sends: the envelope of every WebSocket message (`layout`, `state`,
//! `reply`) and the JSON replies of the HTTP routes.
//!
//! Owns the one shape of a reply, `{"type": "reply", "id": ..., "ok": ..., "error": ...}`,
//! which the request handlers and the authorisation's refusals both give.

use axum::http::{header, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use serde::Serialize;

use super::request::RequestError;
use super::snapshot::{Layout, Snapshot};

/// One message to a client.
#[derive(Serialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub(crate) enum Outgoing<'a> {
    State(&'a Snapshot),
    Layout(&'a Layout),
    Reply {
        id: Option<serde_json::Value>,
        ok: bool,
        error: Option<String>,
    },
}

/// The reply to the request `id`: ok, or its error.
pub(crate) fn reply_json(
    id: Option<serde_json::Value>,
    result: Result<(), &RequestError>,
) -> String {
    let reply = Outgoing::Reply {
        id,
        ok: result.is_ok(),
        error: result.err().map(|e| e.to_string()),
    };
    serde_json::to_string(&reply).unwrap_or_else(|_| r#"{"type":"reply","ok":false}"#.into())
}

/// An HTTP response of JSON `body` with `status`.
pub(crate) fn json_response(status: StatusCode, body: String) -> Response {
    (
        status,
        [(
            header::CONTENT_TYPE,
            HeaderValue::from_static("application/json"),
        )],
        body,
    )
        .into_response()
}
