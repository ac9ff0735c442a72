//! Nested-dissection fill-reducing ordering (George 1973; George & Liu, *Computer Solution of
//! Large Sparse Positive Definite Systems*, ch. 8) of a symmetric pattern.
//!
//! 1. The pattern is compressed: consecutive unknowns with the same closed neighbourhood (the
//!    x, y, z DOFs of one node) become one weighted vertex, so the work is on the node graph.
//! 2. The node graph is bisected recursively: a pseudo-peripheral vertex is found (George &
//!    Liu), its BFS level structure is built, and the level that is the lightest vertex
//!    separator among the balanced ones is taken, thinned to the vertices that touch the far
//!    side. Both halves are ordered first, the separator last.
//! 3. Parts of at most [`LEAF`] vertices are ordered by faer's approximate minimum degree.
//!
//! Everything is sequential and deterministic: the same pattern always gives the same
//! permutation, independent of the number of threads.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::amd;
use faer::sparse::SymbolicSparseColMatRef;

/// Parts with at most this many (compressed) vertices are ordered by AMD.
pub const LEAF: usize = 120;

/// A separator level is acceptable if the lighter side holds at least this share.
pub const MIN_BALANCE: f64 = 0.3;

/// The compressed graph: weighted vertices, adjacency without self loops.
struct Graph {
    ptr: Vec<usize>,
    adj: Vec<u32>,
    weight: Vec<u32>,
}

impl Graph {
    fn nbrs(&self, v: u32) -> &[u32] {
        &self.adj[self.ptr[v as usize]..self.ptr[v as usize + 1]]
    }
}

/// A fill-reducing permutation of the symmetric matrix whose lower triangle has the CSC
/// pattern `col_ptr`, `row_idx` (rows sorted within a column, as [`crate::System`] holds
/// them). Returns `perm` with `perm[new] = old` (faer's forward array).
pub fn nested_dissection(
    n: usize,
    col_ptr: &[usize],
    row_idx: &[usize],
) -> Result<Vec<usize>, String> {
    check_pattern(n, col_ptr, row_idx)?;
    if n == 0 {
        return Ok(Vec::new());
    }
    if n > u32::MAX as usize {
        return Err(format!(
            "{n} unknowns: nested dissection supports < 2³² unknowns"
        ));
    }
    let (members_ptr, graph) = compress(n, col_ptr, row_idx);
    let mut nd = Dissection::new(&graph);
    let all: Vec<u32> = (0..graph.weight.len() as u32).collect();
    nd.order(all)?;
    let mut perm = Vec::with_capacity(n);
    for &s in &nd.out {
        let s = s as usize;
        perm.extend(members_ptr[s]..members_ptr[s + 1]);
    }
    debug_assert_eq!(perm.len(), n);
    Ok(perm)
}

/// METIS 5's multilevel nested dissection (`METIS_NodeND`; Karypis & Kumar, "A fast and high
/// quality multilevel scheme for partitioning irregular graphs", SIAM J. Sci. Comput. 20, 1998)
/// of the same compressed node graph as [`nested_dissection`], the vertex weights being the
/// unknowns per node. Same contract: `perm[new] = old`. Only with the cargo feature `metis`
/// (METIS is built from source by `metis-sys`). METIS runs serially with a fixed seed, so the
/// permutation does not depend on the thread count.
#[cfg(feature = "metis")]
pub fn metis(n: usize, col_ptr: &[usize], row_idx: &[usize]) -> Result<Vec<usize>, String> {
    use metis_sys as m;
    check_pattern(n, col_ptr, row_idx)?;
    if n == 0 {
        return Ok(Vec::new());
    }
    if n > u32::MAX as usize {
        return Err(format!(
            "{n} unknowns: the METIS ordering supports < 2³² unknowns"
        ));
    }
    let (members_ptr, g) = compress(n, col_ptr, row_idx);
    let ns = g.weight.len();
    if ns <= 2 || g.adj.is_empty() {
        return Ok((0..n).collect());
    }
    let big = |what: &str| format!("{what} exceed METIS's 32-bit indices");
    let to_idx = |v: usize, what: &str| m::idx_t::try_from(v).map_err(|_| big(what));
    let mut nv = to_idx(ns, "the nodes")?;
    to_idx(g.adj.len(), "the node graph's edges")?;
    let mut xadj: Vec<m::idx_t> = g.ptr.iter().map(|&p| p as m::idx_t).collect();
    let mut adjncy: Vec<m::idx_t> = g.adj.iter().map(|&v| v as m::idx_t).collect();
    let mut vwgt: Vec<m::idx_t> = g.weight.iter().map(|&w| w as m::idx_t).collect();
    let mut options = [0 as m::idx_t; m::METIS_NOPTIONS as usize];
    let (mut perm, mut iperm) = (vec![0 as m::idx_t; ns], vec![0 as m::idx_t; ns]);
    // One METIS call at a time: the vendored GKlib's allocator bookkeeping is not documented
    // as re-entrant.
    static LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let status = {
        let _guard = LOCK.lock().unwrap_or_else(|e| e.into_inner());
        // SAFETY: every array has the length METIS_NodeND reads or writes (nvtxs + 1 for xadj,
        // xadj[nvtxs] for adjncy, nvtxs for vwgt, perm and iperm, METIS_NOPTIONS options); the
        // graph is symmetric without self loops, as `compress` builds it.
        unsafe {
            m::METIS_SetDefaultOptions(options.as_mut_ptr());
            options[m::moptions_et_METIS_OPTION_NUMBERING as usize] = 0;
            options[m::moptions_et_METIS_OPTION_SEED as usize] = 1;
            m::METIS_NodeND(
                &mut nv,
                xadj.as_mut_ptr(),
                adjncy.as_mut_ptr(),
                vwgt.as_mut_ptr(),
                options.as_mut_ptr(),
                perm.as_mut_ptr(),
                iperm.as_mut_ptr(),
            )
        }
    };
    if status != m::rstatus_et_METIS_OK {
        return Err(format!(
            "METIS_NodeND failed (status {status}) on {ns} nodes"
        ));
    }
    let mut out = Vec::with_capacity(n);
    for &s in &perm {
        let s = usize::try_from(s).map_err(|_| format!("METIS returned vertex {s}"))?;
        let r = members_ptr
            .get(s..s + 2)
            .ok_or(format!("METIS returned vertex {s}"))?;
        out.extend(r[0]..r[1]);
    }
    let mut seen = vec![false; n];
    if out.len() != n || out.iter().any(|&i| std::mem::replace(&mut seen[i], true)) {
        return Err("METIS_NodeND returned no permutation".into());
    }
    Ok(out)
}

/// The inverse of a permutation: `inv[perm[i]] = i`.
pub fn inverse(perm: &[usize]) -> Vec<usize> {
    let mut inv = vec![0; perm.len()];
    for (i, &p) in perm.iter().enumerate() {
        inv[p] = i;
    }
    inv
}

fn check_pattern(n: usize, col_ptr: &[usize], row_idx: &[usize]) -> Result<(), String> {
    if col_ptr.len() != n + 1 || col_ptr[0] != 0 || col_ptr[n] != row_idx.len() {
        return Err(format!(
            "bad CSC pattern: {} column pointers for {n} columns and {} entries",
            col_ptr.len(),
            row_idx.len()
        ));
    }
    if col_ptr.windows(2).any(|w| w[0] > w[1]) {
        return Err("bad CSC pattern: decreasing column pointers".into());
    }
    if let Some(&r) = row_idx.iter().find(|&&r| r >= n) {
        return Err(format!("bad CSC pattern: row {r} in a {n} × {n} matrix"));
    }
    if let Some(j) = (0..n).find(|&j| row_idx[col_ptr[j]..col_ptr[j + 1]].iter().any(|&i| i < j)) {
        return Err(format!(
            "bad CSC pattern: column {j} has an entry above the diagonal (lower triangle expected)"
        ));
    }
    Ok(())
}

/// A well-mixed 64-bit value of a vertex (splitmix64), summed into neighbourhood hashes.
fn mix(v: usize) -> u64 {
    let mut z = (v as u64).wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// Groups consecutive unknowns with equal closed neighbourhoods (checked exactly on the
/// stored triangle, by a 64-bit hash on the rest) and builds the graph of the groups.
/// Returns (`members_ptr`: group `s` is unknowns `members_ptr[s]..members_ptr[s + 1]`, graph).
fn compress(n: usize, col_ptr: &[usize], row_idx: &[usize]) -> (Vec<usize>, Graph) {
    let mut hash = vec![0u64; n];
    let mut deg = vec![0u32; n];
    for j in 0..n {
        hash[j] = hash[j].wrapping_add(mix(j));
        deg[j] += 1;
        for &i in &row_idx[col_ptr[j]..col_ptr[j + 1]] {
            if i != j {
                hash[i] = hash[i].wrapping_add(mix(j));
                hash[j] = hash[j].wrapping_add(mix(i));
                deg[i] += 1;
                deg[j] += 1;
            }
        }
    }
    let col = |j: usize| {
        let c = &row_idx[col_ptr[j]..col_ptr[j + 1]];
        c.iter().copied().filter(move |&i| i > j)
    };
    // A vertex j joins j − 1's group if j − 1 sees j and their parts below the diagonal
    // agree (i.e. col(j − 1) \ {j} = col(j)), and the hashes and degrees agree.
    let mut sv = vec![0u32; n];
    let mut members_ptr = vec![0usize];
    let mut ns = 0u32;
    for j in 0..n {
        let joins = j > 0
            && hash[j] == hash[j - 1]
            && deg[j] == deg[j - 1]
            && col(j - 1).next() == Some(j)
            && col(j - 1).skip(1).eq(col(j));
        if !joins {
            if j > 0 {
                members_ptr.push(j);
            }
            ns += 1;
        }
        sv[j] = ns - 1;
    }
    members_ptr.push(n);
    drop(hash);
    drop(deg);
    let ns = ns as usize;
    let weight: Vec<u32> = members_ptr
        .windows(2)
        .map(|w| (w[1] - w[0]) as u32)
        .collect();
    // Edges between groups from each group's first column: if groups I, J are adjacent and
    // I starts first (at a), every unknown of J is adjacent to a and > a, so it is in col(a).
    let edges = |f: &mut dyn FnMut(usize, usize)| {
        for (s, &r) in members_ptr[..ns].iter().enumerate() {
            for i in col(r) {
                let t = sv[i] as usize;
                if t != s {
                    f(s, t);
                    f(t, s);
                }
            }
        }
    };
    let mut count = vec![0usize; ns + 1];
    edges(&mut |s, _| count[s + 1] += 1);
    for s in 0..ns {
        count[s + 1] += count[s];
    }
    let mut fill = count.clone();
    let mut adj = vec![0u32; count[ns]];
    edges(&mut |s, t| {
        adj[fill[s]] = t as u32;
        fill[s] += 1;
    });
    let mut ptr = vec![0usize; ns + 1];
    let mut w = 0;
    for s in 0..ns {
        let (a, b) = (count[s], count[s + 1]);
        adj[a..b].sort_unstable();
        let mut last = u32::MAX;
        for k in a..b {
            if adj[k] != last {
                last = adj[k];
                adj[w] = last;
                w += 1;
            }
        }
        ptr[s + 1] = w;
    }
    adj.truncate(w);
    adj.shrink_to_fit();
    (members_ptr, Graph { ptr, adj, weight })
}

/// The recursion's state: global scratch arrays indexed by vertex.
struct Dissection<'g> {
    g: &'g Graph,
    /// Id of the part each vertex is in now.
    part: Vec<u32>,
    next_part: u32,
    /// BFS level (−1: not reached) and local index (for the AMD leaves).
    level: Vec<i32>,
    /// Side of each vertex of the part being bisected (0 = A, 1 = B, 2 = separator).
    sides: Vec<u8>,
    /// The order of the compressed vertices, filled left to right.
    out: Vec<u32>,
}

impl<'g> Dissection<'g> {
    fn new(g: &'g Graph) -> Self {
        let n = g.weight.len();
        Dissection {
            g,
            part: vec![0; n],
            next_part: 1,
            level: vec![-1; n],
            sides: vec![0; n],
            out: Vec::with_capacity(n),
        }
    }

    fn new_part(&mut self, verts: &[u32]) {
        let id = self.next_part;
        self.next_part = self.next_part.wrapping_add(1);
        for &v in verts {
            self.part[v as usize] = id;
        }
    }

    /// Orders the part `verts` (all with the same `part` id), appending to `out`.
    fn order(&mut self, verts: Vec<u32>) -> Result<(), String> {
        // An explicit stack (depth-first, left part first) instead of recursion.
        enum Job {
            Order(Vec<u32>),
            Emit(Vec<u32>),
        }
        let mut stack = vec![Job::Order(verts)];
        while let Some(job) = stack.pop() {
            let verts = match job {
                Job::Emit(s) => {
                    self.out.extend_from_slice(&s);
                    continue;
                }
                Job::Order(v) => v,
            };
            if verts.len() <= LEAF {
                self.leaf(&verts)?;
                continue;
            }
            match self.bisect(&verts) {
                None => self.leaf(&verts)?,
                Some((a, b, s)) => {
                    self.new_part(&a);
                    self.new_part(&b);
                    self.new_part(&s);
                    stack.push(Job::Emit(s));
                    stack.push(Job::Order(b));
                    stack.push(Job::Order(a));
                }
            }
        }
        Ok(())
    }

    /// BFS from `root` inside the root's part; returns the vertices by level and level starts.
    fn bfs(&mut self, root: u32) -> (Vec<u32>, Vec<usize>) {
        let p = self.part[root as usize];
        let mut q = vec![root];
        let mut starts = vec![0];
        self.level[root as usize] = 0;
        let mut head = 0;
        let mut lev = 0;
        while head < q.len() {
            let end = q.len();
            starts.push(end);
            for k in head..end {
                for &u in self.g.nbrs(q[k]) {
                    if self.part[u as usize] == p && self.level[u as usize] < 0 {
                        self.level[u as usize] = lev + 1;
                        q.push(u);
                    }
                }
            }
            head = end;
            lev += 1;
        }
        starts.pop();
        starts.push(q.len());
        (q, starts)
    }

    fn clear_levels(&mut self, q: &[u32]) {
        for &v in q {
            self.level[v as usize] = -1;
        }
    }

    /// Splits `verts` into (A, B, separator), or `None` if it is too compact to split.
    #[allow(clippy::type_complexity)]
    fn bisect(&mut self, verts: &[u32]) -> Option<(Vec<u32>, Vec<u32>, Vec<u32>)> {
        let deg = |v: u32| self.g.nbrs(v).len();
        // Pseudo-peripheral root: repeat BFS from a minimum-degree vertex of the last level
        // while the eccentricity grows.
        let mut root = *verts.iter().min_by_key(|&&v| (deg(v), v))?;
        let (mut q, mut starts) = self.bfs(root);
        if q.len() < verts.len() {
            // Disconnected: this component, and the rest, with an empty separator.
            let reached = q.clone();
            self.clear_levels(&q);
            self.new_part(&reached);
            let rest: Vec<u32> = verts
                .iter()
                .copied()
                .filter(|&v| self.part[v as usize] != self.part[reached[0] as usize])
                .collect();
            return Some((reached, rest, Vec::new()));
        }
        for _ in 0..8 {
            let last = &q[starts[starts.len() - 2]..];
            let cand = *last.iter().min_by_key(|&&v| (deg(v), v)).unwrap();
            self.clear_levels(&q);
            let (q2, s2) = self.bfs(cand);
            if s2.len() > starts.len() {
                root = cand;
                (q, starts) = (q2, s2);
            } else {
                self.clear_levels(&q2);
                (q, starts) = self.bfs(root);
                break;
            }
        }
        let nlev = starts.len() - 1;
        if nlev < 3 {
            self.clear_levels(&q);
            return None;
        }
        // Per level: total weight, and the weight of its vertices touching the next level.
        let w = |v: u32| self.g.weight[v as usize] as u64;
        let mut lw = vec![0u64; nlev];
        let mut sw = vec![0u64; nlev];
        for l in 0..nlev {
            for &v in &q[starts[l]..starts[l + 1]] {
                lw[l] += w(v);
                if self.touches(v, l as i32 + 1) {
                    sw[l] += w(v);
                }
            }
        }
        let total: u64 = lw.iter().sum();
        let mut best: Option<(u64, usize)> = None;
        let mut below = 0u64;
        let mut nearest = (u64::MAX, 1);
        for l in 0..nlev {
            if l >= 1 && l + 1 < nlev {
                let wa = below + lw[l] - sw[l];
                let wb = total - below - lw[l];
                let bal = wa.min(wb) as f64 / (wa + wb) as f64;
                if bal >= MIN_BALANCE && best.is_none_or(|(s, _)| sw[l] < s) {
                    best = Some((sw[l], l));
                }
                let off = (2 * below + lw[l]).abs_diff(total);
                if off < nearest.0 {
                    nearest = (off, l);
                }
            }
            below += lw[l];
        }
        let l = best.map_or(nearest.1, |b| b.1) as i32;
        // Sides: 0 = A, 1 = B, 2 = separator, kept in `level`.
        for &v in &q {
            let lv = self.level[v as usize];
            let side = if lv < l || (lv == l && !self.touches(v, l + 1)) {
                0
            } else if lv == l {
                2
            } else {
                1
            };
            self.sides[v as usize] = side;
        }
        self.clear_levels(&q);
        let (mut a, mut b, mut s) = (Vec::new(), Vec::new(), Vec::new());
        for &v in &q {
            match self.sides[v as usize] {
                0 => a.push(v),
                1 => b.push(v),
                _ => s.push(v),
            }
        }
        Some((a, b, s))
    }

    /// Whether `v` has a neighbour on BFS level `l` (within its part).
    fn touches(&self, v: u32, l: i32) -> bool {
        let p = self.part[v as usize];
        self.g
            .nbrs(v)
            .iter()
            .any(|&u| self.part[u as usize] == p && self.level[u as usize] == l)
    }

    /// Orders a small part by AMD on its induced subgraph.
    fn leaf(&mut self, verts: &[u32]) -> Result<(), String> {
        let k = verts.len();
        if k <= 2 {
            self.out.extend_from_slice(verts);
            return Ok(());
        }
        let p = self.part[verts[0] as usize];
        for (i, &v) in verts.iter().enumerate() {
            self.level[v as usize] = i as i32;
        }
        // Lower triangle of the induced subgraph, with diagonal, sorted.
        let mut col_ptr = vec![0usize];
        let mut rows = Vec::new();
        for (i, &v) in verts.iter().enumerate() {
            let start = rows.len();
            rows.push(i);
            for &u in self.g.nbrs(v) {
                if self.part[u as usize] == p {
                    let j = self.level[u as usize] as usize;
                    if j > i {
                        rows.push(j);
                    }
                }
            }
            rows[start..].sort_unstable();
            col_ptr.push(rows.len());
        }
        self.clear_levels(verts);
        let a = SymbolicSparseColMatRef::new_checked(k, k, &col_ptr, None, &rows);
        let (mut fwd, mut inv) = (vec![0usize; k], vec![0usize; k]);
        let mut mem = MemBuffer::try_new(amd::order_scratch::<usize>(k, rows.len()))
            .map_err(|_| "out of memory for the AMD workspace".to_string())?;
        amd::order(
            &mut fwd,
            &mut inv,
            a,
            amd::Control::default(),
            MemStack::new(&mut mem),
        )
        .map_err(|e| format!("AMD of a nested-dissection leaf: {e:?}"))?;
        self.out.extend(fwd.iter().map(|&i| verts[i]));
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::{fill, Ordering};
    use crate::{assemble, Analysis, Material, Model};

    fn is_permutation(p: &[usize], n: usize) -> bool {
        let mut seen = vec![false; n];
        p.len() == n
            && p.iter()
                .all(|&i| i < n && !std::mem::replace(&mut seen[i], true))
    }

    /// Lower-triangle CSC of an undirected graph given by edges (diagonal included).
    fn lower(n: usize, edges: &[(usize, usize)]) -> (Vec<usize>, Vec<usize>) {
        let mut cols: Vec<Vec<usize>> = (0..n).map(|j| vec![j]).collect();
        for &(a, b) in edges {
            cols[a.min(b)].push(a.max(b));
        }
        let mut ptr = vec![0];
        let mut rows = Vec::new();
        for mut c in cols {
            c.sort_unstable();
            c.dedup();
            rows.extend(c);
            ptr.push(rows.len());
        }
        (ptr, rows)
    }

    #[test]
    fn permutation_of_small_and_odd_patterns() {
        // A 3-D grid graph with 3 DOFs per node, two components, and an isolated unknown.
        let (nx, ny, nz) = (9, 7, 6);
        let id = |i, j, k| (i * ny + j) * nz + k;
        let mut edges = Vec::new();
        for i in 0..nx {
            for j in 0..ny {
                for k in 0..nz {
                    for (a, b, c) in [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)] {
                        if i + a < nx && j + b < ny && k + c < nz {
                            edges.push((id(i, j, k), id(i + a, j + b, k + c)));
                        }
                    }
                }
            }
        }
        let nn = nx * ny * nz;
        let mut dof_edges = Vec::new();
        for &(a, b) in &edges {
            for c in 0..3 {
                for d in 0..3 {
                    dof_edges.push((3 * a + c, 3 * b + d));
                    dof_edges.push((3 * nn + 3 * a + c, 3 * nn + 3 * b + d));
                }
            }
        }
        for a in 0..nn {
            for c in 0..3 {
                for d in 0..c {
                    dof_edges.push((3 * a + c, 3 * a + d));
                    dof_edges.push((3 * nn + 3 * a + c, 3 * nn + 3 * a + d));
                }
            }
        }
        let n = 6 * nn + 1;
        let (ptr, rows) = lower(n, &dof_edges);
        let p = nested_dissection(n, &ptr, &rows).unwrap();
        assert!(is_permutation(&p, n));
        assert_eq!(
            p,
            nested_dissection(n, &ptr, &rows).unwrap(),
            "not deterministic"
        );
        for n in 0..4 {
            let (ptr, rows) = lower(n, &[]);
            assert!(is_permutation(
                &nested_dissection(n, &ptr, &rows).unwrap(),
                n
            ));
        }
    }

    #[test]
    fn bad_patterns_are_errors() {
        assert!(nested_dissection(2, &[0, 1], &[0]).is_err());
        assert!(nested_dissection(2, &[0, 1, 2], &[0, 5]).is_err());
        assert!(nested_dissection(2, &[0, 2, 1], &[0, 1]).is_err());
        let e = nested_dissection(2, &[0, 1, 3], &[0, 0, 1]).unwrap_err();
        assert!(e.contains("above the diagonal"), "{e}");
    }

    /// Lower-triangle DOF pattern (3 DOFs a node) of a structured tet10 mesh of n³ cubes,
    /// each split into the 6 Kuhn tetrahedra around its diagonal; the mid-edge nodes lie on
    /// the lattice of half steps.
    fn tet10_grid(n: usize) -> (usize, Vec<usize>, Vec<usize>) {
        let m = 2 * n + 1;
        let id = |p: [usize; 3]| (p[0] * m + p[1]) * m + p[2];
        let mut nbrs: Vec<Vec<usize>> = vec![Vec::new(); m * m * m];
        let perms = [
            [0, 1, 2],
            [0, 2, 1],
            [1, 0, 2],
            [1, 2, 0],
            [2, 0, 1],
            [2, 1, 0],
        ];
        for c in 0..n * n * n {
            let o = [2 * (c / (n * n)), 2 * (c / n % n), 2 * (c % n)];
            for pi in perms {
                let mut v = [o; 4];
                for k in 1..4 {
                    v[k] = v[k - 1];
                    v[k][pi[k - 1]] += 2;
                }
                let mut nodes: Vec<usize> = v.iter().map(|&p| id(p)).collect();
                for a in 0..4 {
                    for b in a + 1..4 {
                        nodes.push(id([0, 1, 2].map(|k| (v[a][k] + v[b][k]) / 2)));
                    }
                }
                for &a in &nodes {
                    nbrs[a].extend(nodes.iter().copied().filter(|&b| b > a));
                }
            }
        }
        let mut ptr = vec![0];
        let mut rows = Vec::new();
        for (a, mut nb) in nbrs.into_iter().enumerate() {
            nb.sort_unstable();
            nb.dedup();
            for c in 0..3 {
                rows.extend(3 * a + c..3 * a + 3);
                rows.extend(nb.iter().flat_map(|&b| 3 * b..3 * b + 3));
                ptr.push(rows.len());
            }
        }
        (3 * m * m * m, ptr, rows)
    }

    /// Nested dissection against AMD on tet10 meshes (printed with `--nocapture`): on a
    /// 152k-DOF structured box it must fill and cost less; on the committed 20k-DOF
    /// cantilever (long and thin, where AMD is near-optimal) it is only reported.
    #[test]
    fn nested_dissection_against_amd_on_tet10() {
        let (n, ptr, rows) = tet10_grid(18);
        let p = nested_dissection(n, &ptr, &rows).unwrap();
        assert!(is_permutation(&p, n));
        let (l_amd, f_amd) = fill(n, &ptr, &rows, Ordering::Amd).unwrap();
        let (l_nd, f_nd) = fill(n, &ptr, &rows, Ordering::NestedDissection).unwrap();
        println!("grid n = {n}: AMD nnz(L) = {l_amd}, flops = {f_amd:.3e}; ND nnz(L) = {l_nd}, flops = {f_nd:.3e}");
        assert!(l_nd < l_amd && f_nd < f_amd);

        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../meshes/verification/cantilever_tet10_h025.msh"
        );
        let mesh = gearfe_msh::read(std::path::Path::new(path)).unwrap();
        let steel = Material {
            youngs_modulus: 200e9,
            poisson_ratio: 0.3,
        };
        let mut m = Model::new(&mesh, Analysis::Solid3d, steel, 1.0).unwrap();
        m.fix_group("clamp", &[0, 1, 2], None).unwrap();
        let sys = assemble(&m).unwrap();
        let p = nested_dissection(sys.n, &sys.col_ptr, &sys.row_idx).unwrap();
        assert!(is_permutation(&p, sys.n));
        let (l_amd, f_amd) = fill(sys.n, &sys.col_ptr, &sys.row_idx, Ordering::Amd).unwrap();
        let (l_nd, f_nd) = fill(
            sys.n,
            &sys.col_ptr,
            &sys.row_idx,
            Ordering::NestedDissection,
        )
        .unwrap();
        println!(
            "cantilever n = {}: AMD nnz(L) = {l_amd}, flops = {f_amd:.3e}; ND nnz(L) = {l_nd}, flops = {f_nd:.3e}",
            sys.n
        );
    }
}
