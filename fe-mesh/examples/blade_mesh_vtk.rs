//! Meshes a coarse Bo 105 blade (NACA 23012, c = 0.27 m, h = 2 mm, l = 4.61 m, e₁ = 0.30 m)
//! with `fe_mesh` alone, prints the section's material areas, the mesh's quality and topology
//! checks, and writes a `.vtu` (and a `.pvd` listing it) for ParaView.
//!
//! The profile is generated here from the NACA 5-digit formulas (230 mean line, 12% thickness
//! applied normal to the camber line), since `fe-mesh` takes profiles as polylines and does not
//! depend on the `section` crate. The `.vtu` carries the `material` cell array (0 = shell,
//! 1 = Rohacell, 2 = honeycomb) and one nodal vector field, `eb_flap_1`: the closed-form
//! Euler-Bernoulli first cantilever bending shape in flap (+Z), tip = 1 — a stand-in to try
//! Filters → Warp By Vector on, not a computed mode (`rotorfe modes --solver fe --vtk` writes
//! those).
//!
//! Run: `cargo run --release -p fe-mesh --example blade_mesh_vtk [-- OUT_DIR]`
//! (default OUT_DIR: `<system temp dir>/fe-mesh-blade-example`).

use std::f64::consts::PI;
use std::path::PathBuf;

use fe_mesh::topology::{coincident_nodes, face_census};
use fe_mesh::vtk::{PvdEntry, VtuFields, write_pvd, write_vtu};
use fe_mesh::{BladeMeshSpec, MeshDivisions, divisions_for_target, mesh_blade};

/// NACA 23012 upper and lower surfaces (x/c, z/c), leading edge → trailing edge, `n + 1`
/// cosine-spaced stations, open trailing edge (Abbott & von Doenhoff, 5-digit series:
/// 230 mean line m = 0.2025, k₁ = 15.957).
fn naca23012(n: usize) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
    let (m, k1, t) = (0.2025, 15.957, 0.12);
    let mut upper = Vec::with_capacity(n + 1);
    let mut lower = Vec::with_capacity(n + 1);
    for i in 0..=n {
        let x = 0.5 * (1.0 - (PI * i as f64 / n as f64).cos());
        let yt = 5.0
            * t
            * (0.2969 * x.sqrt() - 0.1260 * x - 0.3516 * x * x + 0.2843 * x.powi(3)
                - 0.1015 * x.powi(4));
        let (yc, slope) = if x < m {
            (
                k1 / 6.0 * (x.powi(3) - 3.0 * m * x * x + m * m * (3.0 - m) * x),
                k1 / 6.0 * (3.0 * x * x - 6.0 * m * x + m * m * (3.0 - m)),
            )
        } else {
            (k1 * m.powi(3) / 6.0 * (1.0 - x), -k1 * m.powi(3) / 6.0)
        };
        let th = slope.atan();
        upper.push([x - yt * th.sin(), yc + yt * th.cos()]);
        lower.push([x + yt * th.sin(), yc - yt * th.cos()]);
    }
    // The thickness is laid off normal to the cambered mean line, so near the nose the upper
    // surface reaches x/c < 0: split the closed loop at its point of least x/c instead.
    let mut points: Vec<[f64; 2]> = upper.into_iter().rev().collect();
    points.extend(lower.into_iter().skip(1));
    let le = (0..points.len())
        .min_by(|&a, &b| points[a][0].total_cmp(&points[b][0]))
        .unwrap_or(n);
    let upper = points[..=le].iter().rev().copied().collect();
    let lower = points[le..].to_vec();
    (upper, lower)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out_dir: PathBuf = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| std::env::temp_dir().join("fe-mesh-blade-example"));
    std::fs::create_dir_all(&out_dir)?;

    let (upper, lower) = naca23012(80);
    // Placeholder divisions (one shell layer), then balanced ones for about 4,000 bricks: equal
    // element sizes around the contour, at least 3 across the core, span elements no longer than
    // 18 shell thicknesses where the budget allows.
    let mut spec = BladeMeshSpec::bo105(
        upper,
        lower,
        MeshDivisions {
            shell_layers: 1,
            contour: 40,
            core_thickness: 3,
            span: 20,
            span_grading: 1.0,
        },
    );
    spec.divisions = divisions_for_target(&spec, 4_000)?;
    let divisions = spec.divisions;
    let start = std::time::Instant::now();
    let blade = mesh_blade(&spec)?;
    let elapsed = start.elapsed();
    let mesh = &blade.mesh;

    println!(
        "blade mesh: {} elements, {} nodes ({} quads per section x {} span divisions; \
         contour {}, core {}), {:.1} ms",
        mesh.n_elements(),
        mesh.n_nodes(),
        blade.section.quads.len(),
        divisions.span,
        divisions.contour,
        divisions.core_thickness,
        1e3 * elapsed.as_secs_f64()
    );
    println!("section areas:");
    for (m, name) in mesh.material_names.iter().enumerate() {
        println!(
            "  {name:<10} {:>10.4e} m^2   {:>6} elements   max aspect ratio {:.1}",
            blade.section.material_area(m),
            mesh.element_sets.get(name).map_or(0, |s| s.len()),
            blade.max_aspect_ratio_by_material[m]
        );
    }
    // The NACA thickness integrates to ∫ 2 y_t dx = 0.68508 t c² (camber leaves it nearly
    // unchanged); the polygonal section is slightly smaller.
    let area: f64 = (0..mesh.material_names.len())
        .map(|m| blade.section.material_area(m))
        .sum();
    let naca_area = 0.68508 * 0.12 * spec.section.chord * spec.section.chord;
    println!(
        "  total      {area:>10.4e} m^2   (NACA thickness integral {naca_area:.4e} m^2, {:+.2}%)",
        100.0 * (area / naca_area - 1.0)
    );
    let q = mesh.validate()?;
    println!(
        "quality: min scaled Jacobian {:.3} (element {}), aspect ratio max {:.1} (element {}), mean {:.2}",
        q.min_scaled_jacobian,
        q.worst_jacobian_element,
        q.max_aspect_ratio,
        q.worst_aspect_element,
        q.mean_aspect_ratio
    );
    let faces = face_census(mesh);
    let duplicates = coincident_nodes(mesh, 1e-9);
    println!(
        "topology: {} interior faces, {} boundary faces, {} over-shared faces, {} coincident node pairs",
        faces.interior,
        faces.boundary.len(),
        faces.over_shared,
        duplicates.len()
    );
    println!(
        "node sets: root {} nodes at x = {:.2} m, tip {} nodes at x = {:.2} m",
        mesh.node_sets["root"].len(),
        spec.root_offset,
        mesh.node_sets["tip"].len(),
        spec.root_offset + spec.length
    );

    // Euler-Bernoulli clamped-free first bending shape (β₁ l = 1.875104), scaled to tip = 1:
    // φ(ξ) = cosh βξ − cos βξ − σ (sinh βξ − sin βξ), σ = (cosh β + cos β)/(sinh β + sin β).
    let beta: f64 = 1.875_104_068_711_961;
    let sigma = (beta.cosh() + beta.cos()) / (beta.sinh() + beta.sin());
    let phi = |xi: f64| {
        let b = beta * xi;
        b.cosh() - b.cos() - sigma * (b.sinh() - b.sin())
    };
    let tip = phi(1.0);
    let shape: Vec<[f64; 3]> = mesh
        .nodes
        .iter()
        .map(|p| {
            let xi = ((p[0] - spec.root_offset) / spec.length).clamp(0.0, 1.0);
            [0.0, 0.0, phi(xi) / tip]
        })
        .collect();
    let fields = VtuFields {
        point_vectors: vec![("eb_flap_1".to_string(), shape)],
        ..VtuFields::default()
    };
    let vtu = out_dir.join("blade_coarse.vtu");
    write_vtu(&vtu, mesh, &fields)?;
    let pvd = out_dir.join("blade_coarse.pvd");
    write_pvd(
        &pvd,
        &[PvdEntry {
            timestep: 0.0,
            file: "blade_coarse.vtu".to_string(),
        }],
    )?;
    println!(
        "wrote {} ({} bytes) and {}",
        vtu.display(),
        std::fs::metadata(&vtu)?.len(),
        pvd.display()
    );
    println!("ParaView: open the .pvd, Apply, Filters > Warp By Vector, Vectors = eb_flap_1");
    Ok(())
}
