//! Linear least squares `min |X c - y|` by Householder QR (numerically safer than the
//! normal equations for the Fourier basis), with the coefficients' standard errors
//! `s sqrt(diag((R^T R)^-1))`, `s^2 = SSR / (m - p)`.

/// A linear least-squares solution.
#[derive(Clone, Debug, PartialEq)]
pub struct LinearFit {
    /// Coefficients, one per column.
    pub coef: Vec<f64>,
    /// Their standard errors (`None` without degrees of freedom).
    pub std: Option<Vec<f64>>,
    /// Sum of squared residuals.
    pub ssr: f64,
}

/// Solves the least-squares problem for the `m x p` matrix `x` given by rows.
///
/// Returns `None` if `m < p` or the columns are linearly dependent to working precision
/// (a diagonal of `R` below `1e-10` of the largest).
#[must_use]
pub fn least_squares(rows: &[Vec<f64>], y: &[f64]) -> Option<LinearFit> {
    let m = rows.len();
    let p = rows.first().map_or(0, Vec::len);
    if m < p || p == 0 || y.len() != m || rows.iter().any(|r| r.len() != p) {
        return None;
    }
    // Column-major copy, reduced in place.
    let mut a: Vec<Vec<f64>> = (0..p)
        .map(|j| rows.iter().map(|r| r[j]).collect())
        .collect();
    let mut b = y.to_vec();
    let mut diag = vec![0.0; p];
    for k in 0..p {
        let norm = a[k][k..].iter().map(|v| v * v).sum::<f64>().sqrt();
        if norm == 0.0 {
            return None;
        }
        let alpha = if a[k][k] > 0.0 { -norm } else { norm };
        // v = x - alpha e1, stored in a[k][k..].
        a[k][k] -= alpha;
        let vnorm2: f64 = a[k][k..].iter().map(|v| v * v).sum();
        diag[k] = alpha;
        if vnorm2 == 0.0 {
            continue;
        }
        let (head, tail) = a.split_at_mut(k + 1);
        let v = &head[k][k..];
        for col in tail.iter_mut() {
            let dot: f64 = v.iter().zip(&col[k..]).map(|(a, b)| a * b).sum();
            let f = 2.0 * dot / vnorm2;
            for (c, vi) in col[k..].iter_mut().zip(v) {
                *c -= f * vi;
            }
        }
        let dot: f64 = v.iter().zip(&b[k..]).map(|(a, b)| a * b).sum();
        let f = 2.0 * dot / vnorm2;
        for (c, vi) in b[k..].iter_mut().zip(v) {
            *c -= f * vi;
        }
    }
    let big = diag.iter().fold(0.0f64, |mx, d| mx.max(d.abs()));
    if diag.iter().any(|d| d.abs() < 1e-10 * big) {
        return None;
    }
    // R: diagonal in `diag`, above it a[j][i] for i < j.
    let r = |i: usize, j: usize| if i == j { diag[i] } else { a[j][i] };
    let mut coef = vec![0.0; p];
    for i in (0..p).rev() {
        let mut s = b[i];
        for j in i + 1..p {
            s -= r(i, j) * coef[j];
        }
        coef[i] = s / diag[i];
    }
    let ssr: f64 = b[p..].iter().map(|v| v * v).sum();
    let std = (m > p).then(|| {
        let s2 = ssr / (m - p) as f64;
        // diag((R^T R)^-1) = row norms squared of R^-1.
        let mut rinv = vec![vec![0.0; p]; p];
        for c in 0..p {
            for i in (0..=c).rev() {
                let mut s = if i == c { 1.0 } else { 0.0 };
                for j in i + 1..=c {
                    s -= r(i, j) * rinv[j][c];
                }
                rinv[i][c] = s / diag[i];
            }
        }
        rinv.iter()
            .map(|row| (s2 * row.iter().map(|v| v * v).sum::<f64>()).sqrt())
            .collect()
    });
    Some(LinearFit { coef, std, ssr })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fits_a_line_and_matches_the_textbook_errors() {
        let x = [0.0, 1.0, 2.0, 3.0, 4.0];
        let y = [0.1, 0.9, 2.2, 2.8, 4.1];
        let rows: Vec<Vec<f64>> = x.iter().map(|&v| vec![1.0, v]).collect();
        let fit = least_squares(&rows, &y).expect("full rank");
        // Closed form: slope = Sxy / Sxx, intercept = ybar - slope xbar.
        let (xm, ym) = (2.0, 2.02);
        let sxx: f64 = x.iter().map(|v| (v - xm) * (v - xm)).sum();
        let sxy: f64 = x.iter().zip(&y).map(|(a, b)| (a - xm) * (b - ym)).sum();
        let slope = sxy / sxx;
        assert!((fit.coef[1] - slope).abs() < 1e-12);
        assert!((fit.coef[0] - (ym - slope * xm)).abs() < 1e-12);
        let s = (fit.ssr / 3.0).sqrt();
        let std = fit.std.expect("dof");
        assert!((std[1] - s / sxx.sqrt()).abs() < 1e-12);
        assert!((std[0] - s * (1.0 / 5.0 + xm * xm / sxx).sqrt()).abs() < 1e-12);
    }

    #[test]
    fn rejects_dependent_columns() {
        let rows = vec![vec![1.0, 2.0], vec![2.0, 4.0], vec![3.0, 6.0]];
        assert!(least_squares(&rows, &[1.0, 2.0, 3.0]).is_none());
        assert!(least_squares(&[vec![1.0, 2.0]], &[1.0]).is_none());
    }
}
