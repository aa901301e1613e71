//! `checkData` of a DAVE-ML document: static shots and their signals.

use super::super::xml::{self, err};
use super::super::{Shot, Signal};
use super::Reader;
use crate::Result;
use roxmltree::Node;

impl Reader<'_, '_> {
    pub(super) fn check_data(&self, n: Node) -> Result<Vec<Shot>> {
        let d = self.doc;
        let mut shots = Vec::new();
        for s in xml::elements(n) {
            match xml::name(s) {
                "staticShot" => shots.push(self.shot(s)?),
                t if xml::is_documentation(t) => {}
                other => {
                    return Err(err(
                        d,
                        s,
                        format!("unsupported element `{other}` in <checkData>"),
                    ))
                }
            }
        }
        Ok(shots)
    }

    fn shot(&self, n: Node) -> Result<Shot> {
        let d = self.doc;
        let mut shot = Shot {
            name: n.attribute("name").unwrap_or("").trim().to_string(),
            inputs: Vec::new(),
            outputs: Vec::new(),
            internals: Vec::new(),
        };
        for c in xml::elements(n) {
            let list = match xml::name(c) {
                "checkInputs" => &mut shot.inputs,
                "checkOutputs" => &mut shot.outputs,
                "internalValues" => &mut shot.internals,
                t if xml::is_documentation(t) => continue,
                other => {
                    return Err(err(
                        d,
                        c,
                        format!("unsupported element `{other}` in <staticShot>"),
                    ))
                }
            };
            for sig in xml::elements(c) {
                if xml::name(sig) != "signal" {
                    return Err(err(d, sig, "expected <signal>"));
                }
                list.push(self.signal(sig)?);
            }
        }
        Ok(shot)
    }

    fn signal(&self, n: Node) -> Result<Signal> {
        let d = self.doc;
        let mut key: Option<(String, Node)> = None;
        let mut value = None;
        let mut tol = None;
        for c in xml::elements(n) {
            let t = xml::text_of(c);
            match xml::name(c) {
                "signalName" | "varID" | "signalID" => key = Some((t.trim().to_string(), c)),
                "signalValue" => value = Some(xml::number(d, c, "signalValue", &t)?),
                "tol" => tol = Some(xml::number(d, c, "tol", &t)?),
                "signalUnits" => {}
                other => {
                    return Err(err(
                        d,
                        c,
                        format!("unsupported element `{other}` in <signal>"),
                    ))
                }
            }
        }
        let (key, kn) = key.ok_or_else(|| err(d, n, "signal without signalName or varID"))?;
        let var = self
            .lookup(&key)
            .or_else(|| self.vars.iter().position(|v| v.name == key))
            .ok_or_else(|| err(d, kn, format!("check signal `{key}` names no variable")))?;
        let value = value.ok_or_else(|| err(d, n, "signal without signalValue"))?;
        Ok(Signal { var, value, tol })
    }
}
