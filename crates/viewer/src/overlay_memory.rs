//! The overlay's memory table: per resource the bytes requested and where they live, then
//! the plan's requested, allocated (with aliasing) and peak live totals.

use egui::Ui;
use epigraph_graph::accounting::Accounting;
use epigraph_graph::plan::{Placement, Plan};

const MIB: f64 = (1u64 << 20) as f64;

fn mib(bytes: u64) -> String {
    format!("{:.3}", bytes as f64 / MIB)
}

/// The table and the totals; `executor_bytes` is what the device holds.
pub fn memory_table(ui: &mut Ui, plan: &Plan, executor_bytes: u64) {
    let m = &plan.memory;
    ui.label(format!(
        "requested {} MiB, allocated {} MiB ({} B), peak live {} MiB, imported {} MiB; \
         the device holds {} B",
        mib(m.requested_bytes),
        mib(m.allocated_bytes),
        m.allocated_bytes,
        mib(m.peak_live_bytes),
        mib(m.imported_bytes),
        executor_bytes
    ));
    let technique = Accounting::slides().technique(plan);
    ui.label(format!(
        "technique (slides' accounting): requested {} MiB, allocated {} MiB",
        mib(technique.requested_bytes),
        mib(technique.allocated_bytes)
    ));
    let live = plan.live_bytes_per_pass();
    egui::ScrollArea::vertical()
        .max_height(160.0)
        .show(ui, |ui| {
            egui::Grid::new("memory").striped(true).show(ui, |ui| {
                for head in [
                    "resource",
                    "requested MiB",
                    "lives in",
                    "peak live MiB in its passes",
                ] {
                    ui.strong(head);
                }
                ui.end_row();
                for r in &plan.resources {
                    let place = match r.placement {
                        Placement::Unused => "unused".to_owned(),
                        Placement::Imported => "imported".to_owned(),
                        Placement::TextureSlot(s) => {
                            let slot = &plan.texture_slots[s];
                            format!(
                                "slot {s} ({} MiB, {} residents)",
                                mib(slot.bytes),
                                slot.residents.len()
                            )
                        }
                        Placement::Arena(offset) => format!("arena +{offset}"),
                    };
                    let peak = r
                        .lifetime
                        .and_then(|l| live.get(l.first..=l.last))
                        .and_then(|s| s.iter().max().copied());
                    ui.label(&r.name);
                    ui.label(mib(r.bytes));
                    ui.label(place);
                    ui.label(peak.map_or("-".to_owned(), mib));
                    ui.end_row();
                }
            });
        });
}
