//! The additional file (`NAME.add.xml`): a `busStop` per public transport stop, on its SUMO lane,
//! which `sumo -a` loads beside the net and routes' `<stop busStop=...>` refer to.

use crate::model::SumoNet;
use crate::xml::{XSI, empty, f2, schema, start};
use quick_xml::events::{BytesEnd, BytesStart, Event};
use std::io::{self, Write};

pub fn write_additional(m: &SumoNet, out: &mut dyn Write) -> io::Result<()> {
    let mut w = start(out)?;
    let mut root = BytesStart::new("additional");
    let xsd = schema("additional_file.xsd");
    root.push_attribute(XSI);
    root.push_attribute(("xsi:noNamespaceSchemaLocation", xsd.as_str()));
    w.write_event(Event::Start(root))?;
    for s in &m.net.stops {
        let id = format!("stop_{}", s.node);
        let lane = m.lane_id(s.lane);
        let (from, to) = (f2(s.start), f2(s.end));
        let mut attrs = vec![
            ("id", id.as_str()),
            ("lane", lane.as_str()),
            ("startPos", from.as_str()),
            ("endPos", to.as_str()),
        ];
        if let Some(name) = &s.name {
            attrs.push(("name", name.as_str()));
        }
        // Positions rounded to centimetres may pass the lane's end by a rounding.
        attrs.push(("friendlyPos", "true"));
        empty(&mut w, "busStop", &attrs)?;
    }
    w.write_event(Event::End(BytesEnd::new("additional")))?;
    w.get_mut().write_all(b"\n")
}
