//! Which part of the map the panel shows, and how large: the zoom level (two characters per
//! cell so the map reads as squares, one, or one character for a block of `k × k` cells), the
//! rulers' room, and the window that follows the cursor or the robot. Drawing and mouse
//! clicks both read it, so a click always lands on the cell drawn under it.

use ratatui::layout::Rect;

/// The zoom levels, most detailed first: `(characters per cell column, cells per
/// character side)`.
pub const LEVELS: [(usize, usize); 6] = [(2, 1), (1, 1), (1, 2), (1, 4), (1, 8), (1, 16)];

/// The level of one character per cell (the auto level when nothing fits whole).
const ONE_PER_CELL: usize = 1;

/// The map's geometry inside its panel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Viewport {
    /// Characters per drawn column (2: square cells).
    pub cell_width: usize,
    /// Cells per character side (1: every cell drawn; 4: a 4×4 block per character).
    pub scale: usize,
    /// Where the cells go (inside the border, after the rulers).
    pub cells: Rect,
    /// Columns of the row ruler on the left (0: no rulers).
    pub gutter: u16,
    /// The first map row and column drawn.
    pub first_row: usize,
    pub first_col: usize,
    /// Blocks drawn down and across (each `scale` cells).
    pub rows_shown: usize,
    pub cols_shown: usize,
    /// The whole map is drawn, one character or more per cell (no rulers needed).
    pub whole: bool,
}

impl Viewport {
    /// The viewport of a `rows × cols` map in `inner` (the panel inside its border, the
    /// legend's rows already taken off), at zoom level `zoom` (`None`: the most detailed
    /// level at which the whole map fits, or one character per cell), keeping `focus` (the
    /// cursor or the robot, `(row, col)`) in the middle half of the window.
    pub fn new(
        inner: Rect,
        (rows, cols): (usize, usize),
        zoom: Option<usize>,
        focus: (usize, usize),
    ) -> Viewport {
        let height = usize::from(inner.height);
        let width = usize::from(inner.width).saturating_sub(1);
        let fits = |(w, s): (usize, usize)| s == 1 && rows <= height && cols * w <= width;
        let level = zoom
            .unwrap_or_else(|| LEVELS.iter().position(|&l| fits(l)).unwrap_or(ONE_PER_CELL))
            .min(LEVELS.len() - 1);
        let (cell_width, scale) = LEVELS[level];
        let whole = fits((cell_width, scale));
        // Rulers when the map is not all there at full size: a row ruler as wide as the
        // largest row number and a column ruler above.
        let gutter = if whole {
            0
        } else {
            u16::try_from(digits(rows.saturating_sub(1)) + 1).unwrap_or(u16::MAX)
        };
        let ruler_rows = u16::from(!whole);
        let cells = Rect {
            x: inner.x + 1 + gutter,
            y: inner.y + ruler_rows,
            width: inner.width.saturating_sub(1 + gutter),
            height: inner.height.saturating_sub(ruler_rows),
        };
        let (block_rows, block_cols) = (rows.div_ceil(scale), cols.div_ceil(scale));
        let rows_shown = block_rows.min(usize::from(cells.height));
        let cols_shown = block_cols.min(usize::from(cells.width) / cell_width);
        let first_row = window(focus.0 / scale, rows_shown, block_rows) * scale;
        let first_col = window(focus.1 / scale, cols_shown, block_cols) * scale;
        Viewport {
            cell_width,
            scale,
            cells,
            gutter,
            first_row,
            first_col,
            rows_shown,
            cols_shown,
            whole,
        }
    }

    /// The cell `(row, col)` drawn at terminal position `(x, y)` (a block's top-left cell
    /// when zoomed out), if the position is on a drawn cell of a `rows × cols` map.
    pub fn cell_at(&self, x: u16, y: u16, (rows, cols): (usize, usize)) -> Option<(usize, usize)> {
        let across = usize::from(x.checked_sub(self.cells.x)?) / self.cell_width;
        let down = usize::from(y.checked_sub(self.cells.y)?);
        if across >= self.cols_shown || down >= self.rows_shown {
            return None;
        }
        let (row, col) = (
            self.first_row + down * self.scale,
            self.first_col + across * self.scale,
        );
        (row < rows && col < cols).then_some((row, col))
    }

    /// Where cell `(row, col)` is drawn (its block's character when zoomed out), if it is
    /// in the window: the inverse of [`Viewport::cell_at`].
    pub fn position_of(&self, row: usize, col: usize) -> Option<(u16, u16)> {
        let down = row.checked_sub(self.first_row)? / self.scale;
        let across = col.checked_sub(self.first_col)? / self.scale;
        if down >= self.rows_shown || across >= self.cols_shown {
            return None;
        }
        let x = self.cells.x + u16::try_from(across * self.cell_width).ok()?;
        let y = self.cells.y + u16::try_from(down).ok()?;
        Some((x, y))
    }

    /// The map rows `first..end` of drawn row `down`.
    pub fn rows_of(&self, down: usize, rows: usize) -> std::ops::Range<usize> {
        let first = self.first_row + down * self.scale;
        first..(first + self.scale).min(rows)
    }

    /// The map columns of drawn column `across`.
    pub fn cols_of(&self, across: usize, cols: usize) -> std::ops::Range<usize> {
        let first = self.first_col + across * self.scale;
        first..(first + self.scale).min(cols)
    }
}

/// The first block of a window of `shown` blocks out of `total` that keeps block `focus` in
/// its middle half. The window moves by half its size, so it stays put while the focus moves
/// inside it (no jumping on every step) and never leaves the map.
fn window(focus: usize, shown: usize, total: usize) -> usize {
    if shown >= total || shown == 0 {
        return 0;
    }
    let half = (shown / 2).max(1);
    let first = focus.saturating_sub(half / 2) / half * half;
    first.min(total - shown)
}

/// Decimal digits of `n`.
pub fn digits(n: usize) -> usize {
    n.checked_ilog10().map_or(1, |d| d as usize + 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_window_keeps_the_focus_inside_and_moves_by_halves() {
        for total in [1, 7, 50, 100] {
            for shown in 1..=total {
                let mut starts = std::collections::BTreeSet::new();
                for focus in 0..total {
                    let first = window(focus, shown, total);
                    assert!(first + shown <= total, "{focus} {shown} {total}");
                    assert!(
                        (first..first + shown).contains(&focus),
                        "{focus} {shown} {total}"
                    );
                    starts.insert(first);
                }
                // Few distinct windows: they start on multiples of half the window, so the
                // window does not slide with every step.
                let half = (shown / 2).max(1);
                assert!(starts.iter().all(|s| s % half == 0 || s + shown == total));
                assert!(starts.len() <= total / half + 2);
            }
        }
    }

    #[test]
    fn a_small_map_is_drawn_whole_in_squares_and_a_big_one_pans_with_rulers() {
        let inner = Rect::new(1, 1, 60, 30);
        let small = Viewport::new(inner, (10, 20), None, (0, 0));
        assert_eq!((small.cell_width, small.scale, small.whole), (2, 1, true));
        assert_eq!((small.rows_shown, small.cols_shown), (10, 20));
        let big = Viewport::new(inner, (100, 100), None, (99, 99));
        assert_eq!((big.cell_width, big.scale, big.whole), (1, 1, false));
        assert_eq!(big.gutter, 3);
        assert!(big.first_row + big.rows_shown == 100 && big.first_col + big.cols_shown == 100);
        // The far corner is drawn, and a click there selects it.
        let (x, y) = (
            big.cells.x + u16::try_from(99 - big.first_col).unwrap(),
            big.cells.y + u16::try_from(99 - big.first_row).unwrap(),
        );
        assert_eq!(big.cell_at(x, y, (100, 100)), Some((99, 99)));
        // Zoomed out to 4×4 blocks, the whole 100×100 map fits in 25×25 characters.
        let out = Viewport::new(inner, (100, 100), Some(3), (99, 99));
        assert_eq!((out.scale, out.rows_shown, out.cols_shown), (4, 25, 25));
        assert_eq!(out.first_row, 0);
        assert_eq!(
            out.cell_at(out.cells.x + 24, out.cells.y + 24, (100, 100)),
            Some((96, 96))
        );
    }
}
