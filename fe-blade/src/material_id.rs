//! The typed id of each material and element set of the FE blade: which region of the section
//! a material fills (the shell, with its lower skin apart when that skin has a lay-up of its
//! own, the Rohacell or the honeycomb core), the station whose lay-up it takes and the span
//! layer whose non-structural mass it carries ([`crate::lofted`]). The names of the `.inp`
//! materials and element sets are written from these ids and never read back.

use fe_mesh::MaterialRegion;

/// The region of the blade an element set holds: one of the section's material regions, or
/// the lower skin of a shell whose lower skin has a lay-up of its own
/// (`section::SectionSpec::has_lower_skin`, a bending-twist coupled blade). The lower skin is
/// part of the shell: its elements are in both sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ElementRegion {
    /// A material region of the section mesh (the shell's set holds both skins).
    Section(MaterialRegion),
    /// The lower skin of the shell.
    LowerSkin,
}

impl ElementRegion {
    /// Every element region, in the order of the deck's element sets: the section's regions
    /// in material-index order, then the lower skin.
    pub const ALL: [ElementRegion; 4] = [
        Self::Section(MaterialRegion::Shell),
        Self::Section(MaterialRegion::Rohacell),
        Self::Section(MaterialRegion::Honeycomb),
        Self::LowerSkin,
    ];

    /// The name of the region's element set and of its root material (`shell`, `rohacell`,
    /// `honeycomb`, `shell_lower`).
    pub const fn set_name(self) -> &'static str {
        match self {
            Self::Section(r) => r.name(),
            Self::LowerSkin => "shell_lower",
        }
    }

    /// The section's material region the elements lie in (the shell for the lower skin).
    pub const fn material_region(self) -> MaterialRegion {
        match self {
            Self::Section(r) => r,
            Self::LowerSkin => MaterialRegion::Shell,
        }
    }

    /// Whether the elements of a material of region `self` belong to the element set of
    /// `set`: their own region's, and the shell's for the lower skin.
    pub fn is_in(self, set: ElementRegion) -> bool {
        match set {
            Self::Section(r) => self.material_region() == r,
            Self::LowerSkin => self == Self::LowerSkin,
        }
    }
}

impl From<MaterialRegion> for ElementRegion {
    fn from(r: MaterialRegion) -> Self {
        Self::Section(r)
    }
}

/// The id of one material of the FE blade ([`crate::lofted::lofted_materials`]): its region,
/// the station whose materials it has (0 for the root station and every station with the
/// root's materials), and the span layer whose non-structural mass is added to its density.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct MaterialId {
    /// The region the material fills.
    pub region: ElementRegion,
    /// The first station with this material's lay-up and core (0: the root's).
    pub station: usize,
    /// The span layer p of the non-structural mass added to the density, if any.
    pub nonstructural_layer: Option<usize>,
}

impl MaterialId {
    /// The root station's material of a region, without added mass.
    pub fn root(region: ElementRegion) -> Self {
        Self {
            region,
            station: 0,
            nonstructural_layer: None,
        }
    }

    /// The material's name in the mesh and the deck: the region's set name, then `_s{k}` for
    /// station k > 0, then `_nsm{p}` for the non-structural mass of layer p (`shell`,
    /// `rohacell_s2`, `shell_lower_nsm7`, ...), so a uniform blade's names are the regions'.
    pub fn name(&self) -> String {
        let mut name = self.region.set_name().to_string();
        if self.station > 0 {
            name.push_str(&format!("_s{}", self.station));
        }
        if let Some(p) = self.nonstructural_layer {
            name.push_str(&format!("_nsm{p}"));
        }
        name
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The names are the `.inp` names of the lofted blade (module docs of [`crate::lofted`]),
    /// and set membership follows the regions: the lower skin is in the shell's set and its
    /// own, a core material only in its core's.
    #[test]
    fn names_and_set_membership() {
        let lower = MaterialId {
            region: ElementRegion::LowerSkin,
            station: 2,
            nonstructural_layer: Some(7),
        };
        assert_eq!(lower.name(), "shell_lower_s2_nsm7");
        assert_eq!(
            MaterialId::root(MaterialRegion::Rohacell.into()).name(),
            "rohacell"
        );
        let names: Vec<&str> = ElementRegion::ALL.iter().map(|r| r.set_name()).collect();
        assert_eq!(names, ["shell", "rohacell", "honeycomb", "shell_lower"]);
        let shell = ElementRegion::Section(MaterialRegion::Shell);
        assert!(lower.region.is_in(shell) && lower.region.is_in(ElementRegion::LowerSkin));
        assert!(!shell.is_in(ElementRegion::LowerSkin));
        let honeycomb = ElementRegion::Section(MaterialRegion::Honeycomb);
        assert!(honeycomb.is_in(honeycomb) && !honeycomb.is_in(shell));
    }
}
