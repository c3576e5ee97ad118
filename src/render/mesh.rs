//! A robot's own shape as triangles: each part (a mesh file's triangles, or a box, cylinder,
//! sphere or capsule made here) placed in the frame of the body it rides on, all parts in one
//! indexed list for the GPU. Each frame moves only the bodies' placements (a uniform of eight
//! matrices), so the triangles go to the GPU once per robot.

use std::sync::Arc;

/// One vertex of a robot's shape: where it lies in its body's frame, its normal there, its
/// sRGB colour and its body (0: the base, k + 1: moving body k).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct MeshVertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
    pub color: [u8; 4],
    pub body: u32,
}

/// Bodies a shape's vertices may ride on: the base and seven moving bodies (`mesh.wgsl`).
pub const MESH_BODIES: usize = 8;

/// Triangles in a part's own frame, m: positions, normals per position (or none: each face is
/// lit flat), faces as three position indices.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Triangles {
    pub positions: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    pub faces: Vec<[u32; 3]>,
    /// The file's own colour (its material's), unmultiplied RGBA in 0..1.
    pub color: Option<[f32; 4]>,
}

/// A rigid placement: a rotation (rows) then a translation, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame3 {
    pub rotation: [[f64; 3]; 3],
    pub translation: [f64; 3],
}

impl Frame3 {
    pub const IDENTITY: Frame3 = Frame3 {
        rotation: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        translation: [0.0; 3],
    };

    fn rotate(&self, v: [f64; 3]) -> [f64; 3] {
        self.rotation
            .map(|row| row[0] * v[0] + row[1] * v[1] + row[2] * v[2])
    }

    fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        let r = self.rotate(p);
        [0, 1, 2].map(|k| r[k] + self.translation[k])
    }

    /// As `mesh.wgsl` reads a body's placement: a column-major 4 x 4 matrix.
    pub fn column_major(&self) -> [f32; 16] {
        let (r, t) = (self.rotation, self.translation);
        let mut m = [0.0f32; 16];
        for column in 0..3 {
            for row in 0..3 {
                m[4 * column + row] = r[row][column] as f32;
            }
        }
        m[12..15].copy_from_slice(&t.map(|v| v as f32));
        m[15] = 1.0;
        m
    }
}

/// One part of a robot's shape: triangles, scaled per axis then placed in a body's frame, and
/// the colour they are drawn in where the URDF gives one.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    /// 0: the base; k + 1: moving body k.
    pub body: usize,
    pub frame: Frame3,
    pub scale: [f64; 3],
    pub triangles: Arc<Triangles>,
    /// The URDF's colour, over the file's own.
    pub color: Option<[f32; 4]>,
}

/// A robot's whole shape, ready for the GPU.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct BodyMesh {
    pub vertices: Vec<MeshVertex>,
    pub indices: Vec<u32>,
    /// Tells one shape from another (the GPU keeps the buffers of the last one it drew).
    pub id: u64,
}

/// Drawn where neither the URDF nor the file gives a colour.
const NEUTRAL: [f32; 4] = [0.72, 0.74, 0.78, 1.0];

impl BodyMesh {
    /// The parts in one list; a part on a body beyond [`MESH_BODIES`] is left out.
    pub fn new(parts: &[Part], id: u64) -> Self {
        let mut mesh = Self {
            id,
            ..Self::default()
        };
        for part in parts.iter().filter(|p| p.body < MESH_BODIES) {
            mesh.add(part);
        }
        mesh
    }

    fn add(&mut self, part: &Part) {
        let triangles = &part.triangles;
        let color = (part.color.or(triangles.color).unwrap_or(NEUTRAL))
            .map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8);
        let scale = part.scale;
        let position = |p: [f32; 3]| {
            let scaled = [0, 1, 2].map(|k| f64::from(p[k]) * scale[k]);
            part.frame.apply(scaled).map(|v| v as f32)
        };
        // A normal under a scale: divided by it, then turned.
        let normal = |n: [f32; 3]| {
            let n = [0, 1, 2].map(|k| f64::from(n[k]) / scale[k]);
            let length = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt().max(1e-12);
            part.frame.rotate(n.map(|v| v / length)).map(|v| v as f32)
        };
        let body = part.body as u32;
        let count = triangles.positions.len() as u32;
        let valid = |face: &&[u32; 3]| face.iter().all(|&i| i < count);
        if triangles.normals.len() == triangles.positions.len() {
            let first = self.vertices.len() as u32;
            self.vertices
                .extend(
                    (triangles.positions.iter().zip(&triangles.normals)).map(|(&p, &n)| {
                        MeshVertex {
                            position: position(p),
                            normal: normal(n),
                            color,
                            body,
                        }
                    }),
                );
            for face in triangles.faces.iter().filter(valid) {
                self.indices.extend(face.map(|i| first + i));
            }
            return;
        }
        // Without normals: each face its own three vertices, lit flat.
        for face in triangles.faces.iter().filter(valid) {
            let corners = face.map(|i| position(triangles.positions[i as usize]));
            let flat = face_normal(corners);
            for corner in corners {
                self.indices.push(self.vertices.len() as u32);
                self.vertices.push(MeshVertex {
                    position: corner,
                    normal: flat,
                    color,
                    body,
                });
            }
        }
    }

    /// Its triangles.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// The shape in at most `budget` triangles, by vertex clustering: the vertices of a body
    /// and colour in one cube of a grid are merged at their mean (a vertex per main direction
    /// of their normals, so an edge stays sharp), and the triangles that collapse are dropped.
    /// The grid starts at 1/400 of the shape's diagonal and coarsens by half until the shape
    /// fits. A software renderer draws a triangle whatever its size (SwiftShader, the page
    /// without a GPU: the UR5's 96,000 cost it 50 ms a frame).
    pub fn simplified(self, budget: usize) -> Self {
        if self.triangle_count() <= budget {
            return self;
        }
        let (mut low, mut high) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
        for v in &self.vertices {
            for k in 0..3 {
                low[k] = low[k].min(v.position[k]);
                high[k] = high[k].max(v.position[k]);
            }
        }
        let diagonal = (0..3)
            .map(|k| (high[k] - low[k]).powi(2))
            .sum::<f32>()
            .sqrt();
        let mut cell = diagonal / 400.0;
        loop {
            let merged = self.clustered(cell);
            if merged.triangle_count() <= budget || cell > diagonal {
                return merged;
            }
            cell *= 1.5;
        }
    }

    /// The shape with its vertices merged in cubes of side `cell`, m.
    fn clustered(&self, cell: f32) -> Self {
        use std::collections::HashMap;
        type Place = (u32, [u8; 4], [i32; 3]);
        let mut places: HashMap<Place, usize> = HashMap::new();
        let mut sums: Vec<([f64; 3], u32)> = Vec::new();
        let mut vertices: HashMap<(usize, u8), u32> = HashMap::new();
        let mut merged = Self {
            id: self.id,
            ..Self::default()
        };
        let mut normals: Vec<[f32; 3]> = Vec::new();
        // Each old vertex's new vertex and place.
        let mut map: Vec<(u32, usize)> = Vec::with_capacity(self.vertices.len());
        for v in &self.vertices {
            let at = v.position.map(|x| (x / cell).floor() as i32);
            let next = places.len();
            let place = *places.entry((v.body, v.color, at)).or_insert(next);
            if place == sums.len() {
                sums.push(([0.0; 3], 0));
            }
            for k in 0..3 {
                sums[place].0[k] += f64::from(v.position[k]);
            }
            sums[place].1 += 1;
            let next = merged.vertices.len() as u32;
            let index = *vertices
                .entry((place, main_direction(v.normal)))
                .or_insert(next);
            if index == next {
                merged.vertices.push(MeshVertex {
                    normal: [0.0; 3],
                    ..*v
                });
                normals.push([0.0; 3]);
            }
            for k in 0..3 {
                normals[index as usize][k] += v.normal[k];
            }
            map.push((index, place));
        }
        let mut place_of = vec![0; merged.vertices.len()];
        for &(index, place) in &map {
            place_of[index as usize] = place;
        }
        for (vertex, (&place, normal)) in merged
            .vertices
            .iter_mut()
            .zip(place_of.iter().zip(&normals))
        {
            let (sum, count) = sums[place];
            vertex.position = sum.map(|s| (s / f64::from(count)) as f32);
            let length = normal.iter().map(|n| n * n).sum::<f32>().sqrt().max(1e-12);
            vertex.normal = normal.map(|n| n / length);
        }
        let mut seen = std::collections::HashSet::new();
        for face in self.indices.chunks_exact(3) {
            let [a, b, c] = [face[0], face[1], face[2]].map(|i| map[i as usize]);
            if a.1 == b.1 || b.1 == c.1 || a.1 == c.1 {
                continue;
            }
            let mut key = [a.1, b.1, c.1];
            key.sort_unstable();
            if seen.insert(key) {
                merged.indices.extend([a.0, b.0, c.0]);
            }
        }
        merged
    }
}

/// Which of the six axis directions a normal is nearest.
fn main_direction(n: [f32; 3]) -> u8 {
    let k = (0..3)
        .max_by(|&i, &j| n[i].abs().total_cmp(&n[j].abs()))
        .unwrap_or(0);
    2 * k as u8 + u8::from(n[k] < 0.0)
}

fn face_normal([a, b, c]: [[f32; 3]; 3]) -> [f32; 3] {
    let u = [0, 1, 2].map(|k| b[k] - a[k]);
    let v = [0, 1, 2].map(|k| c[k] - a[k]);
    let n = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    let length = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if length > 0.0 {
        n.map(|v| v / length)
    } else {
        [0.0, 0.0, 1.0]
    }
}

/// Segments around a round shape: a cylinder of 30 cm drawn 300 points wide strays under a point.
const AROUND: u32 = 32;
/// Rings from pole to pole of a sphere (or a capsule's cap).
const RINGS: u32 = 16;

/// A box of `size` (m) centred at its origin, a flat face each side.
pub fn box_triangles(size: [f64; 3]) -> Triangles {
    let h = size.map(|v| 0.5 * v as f32);
    let mut out = Triangles::default();
    for axis in 0..3 {
        for sign in [-1.0f32, 1.0] {
            let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
            let first = out.positions.len() as u32;
            for (a, b) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                let mut p = [0.0; 3];
                p[axis] = sign * h[axis];
                p[u] = a * h[u];
                p[v] = b * h[v];
                out.positions.push(p);
                let mut n = [0.0; 3];
                n[axis] = sign;
                out.normals.push(n);
            }
            // Counter-clockwise seen from outside: u x v is +axis.
            if sign > 0.0 {
                out.faces.push([first, first + 1, first + 2]);
                out.faces.push([first, first + 2, first + 3]);
            } else {
                out.faces.push([first, first + 2, first + 1]);
                out.faces.push([first, first + 3, first + 2]);
            }
        }
    }
    out
}

/// A cylinder along z of `radius` and `length` (m) centred at its origin, with its two caps.
pub fn cylinder_triangles(radius: f64, length: f64) -> Triangles {
    let (r, h) = (radius as f32, 0.5 * length as f32);
    let mut out = Triangles::default();
    let around = |k: u32| {
        let angle = std::f32::consts::TAU * k as f32 / AROUND as f32;
        (angle.cos(), angle.sin())
    };
    // The side: a ring of vertices at each end, normals outward.
    for z in [-h, h] {
        for k in 0..AROUND {
            let (c, s) = around(k);
            out.positions.push([r * c, r * s, z]);
            out.normals.push([c, s, 0.0]);
        }
    }
    for k in 0..AROUND {
        let next = (k + 1) % AROUND;
        out.faces.push([k, next, AROUND + next]);
        out.faces.push([k, AROUND + next, AROUND + k]);
    }
    // The caps: a centre and a ring each, normals along z.
    for (z, nz) in [(-h, -1.0), (h, 1.0)] {
        let centre = out.positions.len() as u32;
        out.positions.push([0.0, 0.0, z]);
        out.normals.push([0.0, 0.0, nz]);
        for k in 0..AROUND {
            let (c, s) = around(k);
            out.positions.push([r * c, r * s, z]);
            out.normals.push([0.0, 0.0, nz]);
        }
        for k in 0..AROUND {
            let (a, b) = (centre + 1 + k, centre + 1 + (k + 1) % AROUND);
            // Counter-clockwise seen from outside: the bottom's turned over.
            out.faces.push(if nz > 0.0 {
                [centre, a, b]
            } else {
                [centre, b, a]
            });
        }
    }
    out
}

/// A sphere of `radius` (m) at its origin.
pub fn sphere_triangles(radius: f64) -> Triangles {
    capsule_triangles(radius, 0.0)
}

/// A capsule along z: a cylinder of `radius` and `length` (m) between two half spheres, centred
/// at its origin (a sphere at length 0).
pub fn capsule_triangles(radius: f64, length: f64) -> Triangles {
    let (r, h) = (radius as f32, 0.5 * length as f32);
    let mut out = Triangles::default();
    // Rings from the bottom pole to the top; the equator twice (the ends of the cylinder).
    let mut rings = Vec::new();
    for k in 0..=RINGS {
        let polar = std::f32::consts::PI * (1.0 - k as f32 / RINGS as f32);
        let (z, ring) = (polar.cos(), polar.sin());
        if k <= RINGS / 2 {
            rings.push((z, ring, -h));
        }
        if k >= RINGS / 2 {
            rings.push((z, ring, h));
        }
    }
    for &(z, ring, shift) in &rings {
        for k in 0..=AROUND {
            let angle = std::f32::consts::TAU * k as f32 / AROUND as f32;
            let n = [ring * angle.cos(), ring * angle.sin(), z];
            out.positions.push([r * n[0], r * n[1], r * n[2] + shift]);
            out.normals.push(n);
        }
    }
    let row = AROUND + 1;
    for ring in 0..rings.len() as u32 - 1 {
        for k in 0..AROUND {
            let (a, b) = (ring * row + k, (ring + 1) * row + k);
            out.faces.push([a, a + 1, b + 1]);
            out.faces.push([a, b + 1, b]);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn extent(t: &Triangles) -> ([f32; 3], [f32; 3]) {
        let mut low = [f32::INFINITY; 3];
        let mut high = [f32::NEG_INFINITY; 3];
        for p in &t.positions {
            for k in 0..3 {
                low[k] = low[k].min(p[k]);
                high[k] = high[k].max(p[k]);
            }
        }
        (low, high)
    }

    /// The volume a closed mesh encloses, by the divergence theorem, m^3 (negative where its
    /// faces turn inward).
    fn volume(t: &Triangles) -> f64 {
        t.faces
            .iter()
            .map(|f| {
                let [a, b, c] = f.map(|i| t.positions[i as usize].map(f64::from));
                let cross = [
                    b[1] * c[2] - b[2] * c[1],
                    b[2] * c[0] - b[0] * c[2],
                    b[0] * c[1] - b[1] * c[0],
                ];
                (a[0] * cross[0] + a[1] * cross[1] + a[2] * cross[2]) / 6.0
            })
            .sum::<f64>()
    }

    #[test]
    fn the_shapes_have_the_size_and_volume_urdf_gives_them() {
        let cube = box_triangles([0.1, 0.2, 0.3]);
        assert_eq!(extent(&cube), ([-0.05, -0.1, -0.15], [0.05, 0.1, 0.15]));
        assert!((volume(&cube) - 0.006).abs() < 1e-9);
        // A polygon of 32 sides has sin(2 pi / 32) 32 / (2 pi) = 99.4% of its circle's area.
        let polygon = (AROUND as f64 / 2.0) * (std::f64::consts::TAU / AROUND as f64).sin();
        let cylinder = cylinder_triangles(0.1, 0.4);
        assert!((volume(&cylinder) - polygon * 0.01 * 0.4).abs() < 1e-6);
        let (low, high) = extent(&cylinder);
        assert!((low[2] + 0.2).abs() < 1e-7 && (high[2] - 0.2).abs() < 1e-7);
        let sphere = sphere_triangles(0.5);
        let exact = 4.0 / 3.0 * std::f64::consts::PI * 0.125;
        // Inscribed, so under the sphere's volume; and every face lies farther from the
        // centre than r cos(a), a the half diagonal of a cell (steps of 2 pi / 32 around
        // and pi / 16 along), so the ball of that radius is inside.
        let step = std::f64::consts::TAU / AROUND as f64;
        let inside = (std::f64::consts::SQRT_2 * step / 2.0).cos().powi(3);
        let v = volume(&sphere);
        assert!(v < exact && v > exact * inside, "{v} {exact}");
        let capsule = capsule_triangles(0.1, 0.4);
        let (low, high) = extent(&capsule);
        assert!((low[2] + 0.3).abs() < 1e-6 && (high[2] - 0.3).abs() < 1e-6);
    }

    #[test]
    fn a_simplified_shape_keeps_its_size_and_within_its_budget() {
        let sphere = |body| Part {
            body,
            frame: Frame3::IDENTITY,
            scale: [1.0; 3],
            triangles: Arc::new(sphere_triangles(0.5)),
            color: None,
        };
        let whole = BodyMesh::new(&[sphere(1), sphere(2)], 7);
        let count = whole.triangle_count();
        let simple = whole.clone().simplified(count / 4);
        assert!(simple.triangle_count() <= count / 4 && simple.triangle_count() > count / 20);
        assert_eq!(simple.id, 7);
        // Merged at means of points on the sphere: inside it, and by at most a cell's
        // diagonal (the grid is at most a diagonal of the shape / 400 x 1.5^k coarse, and
        // here a few steps suffice) from it.
        for v in &simple.vertices {
            let r = v.position.iter().map(|x| x * x).sum::<f32>().sqrt();
            assert!(r <= 0.5 + 1e-6 && r > 0.4, "{r}");
            assert!((v.normal.iter().map(|x| x * x).sum::<f32>() - 1.0).abs() < 1e-5);
        }
        // The two bodies' vertices stay apart.
        assert!(
            simple.vertices.iter().any(|v| v.body == 1)
                && simple.vertices.iter().any(|v| v.body == 2)
        );
        let indices_valid = simple
            .indices
            .iter()
            .all(|&i| (i as usize) < simple.vertices.len());
        assert!(indices_valid);
        let small = BodyMesh::new(&[sphere(1)], 1);
        assert_eq!(
            small.clone().simplified(usize::MAX),
            small,
            "under budget: as it was"
        );
    }

    #[test]
    fn a_part_is_scaled_placed_and_coloured_on_its_body() {
        let triangles = Arc::new(Triangles {
            positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            normals: Vec::new(),
            faces: vec![[0, 1, 2], [0, 1, 9]],
            color: Some([0.0, 1.0, 0.0, 1.0]),
        });
        // A quarter turn about z, then 1 m up.
        let frame = Frame3 {
            rotation: [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
            translation: [0.0, 0.0, 1.0],
        };
        let part = |color| Part {
            body: 3,
            frame,
            scale: [2.0, 1.0, 1.0],
            triangles: triangles.clone(),
            color,
        };
        let mesh = BodyMesh::new(
            &[
                part(None),
                Part {
                    body: 8,
                    ..part(None)
                },
            ],
            1,
        );
        assert_eq!(mesh.triangle_count(), 1, "the bad face and body 8 left out");
        let corners: Vec<[f32; 3]> = mesh.vertices.iter().map(|v| v.position).collect();
        assert_eq!(
            corners,
            [[0.0, 0.0, 1.0], [0.0, 2.0, 1.0], [-1.0, 0.0, 1.0]]
        );
        assert!(
            mesh.vertices
                .iter()
                .all(|v| v.body == 3 && v.normal == [0.0, 0.0, 1.0])
        );
        assert_eq!(
            mesh.vertices[0].color,
            [0, 255, 0, 255],
            "the file's colour"
        );
        let red = BodyMesh::new(&[part(Some([1.0, 0.0, 0.0, 1.0]))], 2);
        assert_eq!(
            red.vertices[0].color,
            [255, 0, 0, 255],
            "the URDF's, over the file's"
        );
        // The matrix mesh.wgsl reads carries (1, 0, 0) to (0, 1, 1).
        let m = frame.column_major();
        let moved = [0, 1, 2].map(|row| m[row] + m[12 + row]);
        assert_eq!(moved, [0.0, 1.0, 1.0]);
    }
}
