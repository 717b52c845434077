//! A trained motor network evaluated inside the simulator, so that training-data synthesis can
//! let the network drive a muscle group while the oracle labels the states it reaches
//! (DAgger, Ross et al. 2011: `control::synth`, `Simulation::synth_dagger`).
//!
//! The network is the training package's `model.MLP` with identity features, read from its
//! weights: y = Lₖ(ReLU(… L₁((x − μx) / σx))) · σy + μy, with Lᵢ(v) = Wᵢ v + bᵢ; the output is
//! Δa, either y itself or y − a_c (the model predicting the desired activations a_d and
//! returning them relative to a_c, the input columns `current`). In float32, as the exported
//! ONNX computes. This is not the browser's inference path (onnxruntime-web runs the shipped
//! files there); it is the same function for the synthesis loop, where calling out to torch
//! for every control tick of every worker thread would serialise the work.

use nalgebra::{DMatrix, DVector};

use crate::error::{SimError, SimResult};

/// The hidden layers' nonlinearity.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Activation {
    /// max(0, x), the shipped networks' nonlinearity.
    Relu,
    /// tanh x (a sweep alternative).
    Tanh,
}

impl Activation {
    /// Parses the training config's name ("relu" or "tanh").
    pub fn parse(name: &str) -> SimResult<Self> {
        match name {
            "relu" => Ok(Activation::Relu),
            "tanh" => Ok(Activation::Tanh),
            other => Err(SimError::invalid("policy activation", format!("'{other}'"), "'relu' or 'tanh'")),
        }
    }

    fn apply(self, v: &mut DVector<f32>) {
        match self {
            Activation::Relu => v.apply(|x| *x = x.max(0.0)),
            Activation::Tanh => v.apply(|x| *x = x.tanh()),
        }
    }
}

/// One affine layer: `weight` row-major (outputs × inputs), as torch's `nn.Linear.weight`.
#[derive(Clone, Debug)]
pub struct Layer {
    /// Outputs × inputs, row-major.
    pub weight: Vec<f32>,
    /// One per output.
    pub bias: Vec<f32>,
}

/// A motor network: layers, normalisation and output convention (module header).
#[derive(Clone, Debug)]
pub struct MotorPolicy {
    /// (W, b) per layer.
    layers: Vec<(DMatrix<f32>, DVector<f32>)>,
    in_mean: Vec<f32>,
    in_std: Vec<f32>,
    out_mean: Vec<f32>,
    out_std: Vec<f32>,
    activation: Activation,
    /// Input columns (start, stop) the output is relative to (y − x[start..stop]), or None.
    current: Option<(usize, usize)>,
}

impl MotorPolicy {
    /// Builds a policy, checking that the shapes chain (layer i's inputs = layer i − 1's
    /// outputs, the first = the normalisation's input count, the last = the output
    /// normalisation's count), that every value is finite, the stds positive and `current`
    /// a range of outputs-many input columns. Errors name the offending part.
    pub fn new(layers: Vec<Layer>, normalisation: [Vec<f32>; 4], activation: Activation, current: Option<(usize, usize)>) -> SimResult<Self> {
        let [in_mean, in_std, out_mean, out_std] = normalisation;
        if layers.is_empty() {
            return Err(SimError::invalid("policy layers", 0, "at least one layer"));
        }
        if in_std.len() != in_mean.len() || out_std.len() != out_mean.len() {
            return Err(SimError::invalid("policy normalisation", format!("{} / {} input and {} / {} output means / stds", in_mean.len(), in_std.len(), out_mean.len(), out_std.len()), "a mean and a std per input and per output"));
        }
        let mut width = in_mean.len();
        for (i, layer) in layers.iter().enumerate() {
            let rows = layer.bias.len();
            if rows == 0 || layer.weight.len() != rows * width {
                return Err(SimError::invalid(&format!("policy layer {i} weight"), format!("{} values for {rows} outputs", layer.weight.len()), &format!("{rows} × {width} (outputs × the previous width)")));
            }
            width = rows;
        }
        if width != out_mean.len() {
            return Err(SimError::invalid("policy output count", width, &format!("{} (the output normalisation's)", out_mean.len())));
        }
        for (what, v) in [("input mean", &in_mean), ("input std", &in_std), ("output mean", &out_mean), ("output std", &out_std)] {
            if let Some((k, x)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
                return Err(SimError::invalid(&format!("policy {what}[{k}]"), x, "a finite number"));
            }
        }
        for (what, v) in [("input std", &in_std), ("output std", &out_std)] {
            if let Some((k, x)) = v.iter().enumerate().find(|(_, x)| **x <= 0.0) {
                return Err(SimError::invalid(&format!("policy {what}[{k}]"), x, "a positive number"));
            }
        }
        for (i, layer) in layers.iter().enumerate() {
            if let Some(x) = layer.weight.iter().chain(&layer.bias).find(|x| !x.is_finite()) {
                return Err(SimError::invalid(&format!("policy layer {i}"), x, "finite weights and biases"));
            }
        }
        if let Some((start, stop)) = current {
            if stop <= start || stop - start != width || stop > in_mean.len() {
                return Err(SimError::invalid("policy current columns", format!("({start}, {stop})"), &format!("{width} of the {} input columns", in_mean.len())));
            }
        }
        let mut n_in = in_mean.len();
        let layers = layers
            .into_iter()
            .map(|l| {
                let w = DMatrix::from_row_slice(l.bias.len(), n_in, &l.weight);
                n_in = l.bias.len();
                (w, DVector::from_vec(l.bias))
            })
            .collect();
        Ok(Self { layers, in_mean, in_std, out_mean, out_std, activation, current })
    }

    /// Input count.
    pub fn inputs(&self) -> usize {
        self.in_mean.len()
    }

    /// Output count (the group's muscles).
    pub fn outputs(&self) -> usize {
        self.out_mean.len()
    }

    /// The network's Δa for one raw input row (len = `inputs()`), in float32 as the ONNX
    /// model computes it. Errors on a wrong length or a non-finite result.
    pub fn delta(&self, input: &[f64]) -> SimResult<Vec<f64>> {
        if input.len() != self.inputs() {
            return Err(SimError::invalid("policy input length", input.len(), &format!("{}", self.inputs())));
        }
        let mut v = DVector::from_iterator(input.len(), input.iter().zip(self.in_mean.iter().zip(&self.in_std)).map(|(&x, (m, s))| (x as f32 - m) / s));
        let last = self.layers.len() - 1;
        for (i, (w, b)) in self.layers.iter().enumerate() {
            v = w * v + b;
            if i < last {
                self.activation.apply(&mut v);
            }
        }
        let y = v.iter().zip(self.out_mean.iter().zip(&self.out_std)).enumerate().map(|(k, (&y, (m, s)))| {
            let y = y * s + m;
            match self.current {
                Some((start, _)) => y - input[start + k] as f32,
                None => y,
            }
        });
        let delta: Vec<f64> = y.map(f64::from).collect();
        if let Some((k, x)) = delta.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(SimError { message: format!("policy output [{k}] is {x} (the network diverged on this input)") });
        }
        Ok(delta)
    }
}

#[cfg(test)]
mod tests {
    //! The evaluator computes the MLP: a hand-sized net gives the hand-computed answer, the
    //! current-relative convention subtracts a_c, and bad shapes are refused by name.
    use super::*;

    fn tiny(current: Option<(usize, usize)>) -> MotorPolicy {
        // 2 inputs → 2 hidden (ReLU) → 2 outputs.
        let l1 = Layer { weight: vec![1.0, -1.0, 0.5, 0.5], bias: vec![0.0, -1.0] };
        let l2 = Layer { weight: vec![2.0, 0.0, 1.0, 1.0], bias: vec![0.1, 0.0] };
        MotorPolicy::new(vec![l1, l2], [vec![1.0, 0.0], vec![2.0, 1.0], vec![0.0, 1.0], vec![1.0, 0.5]], Activation::Relu, current).unwrap()
    }

    #[test]
    fn evaluates_the_mlp() {
        // x = (3, 4): normalised (1, 4); hidden = relu(1 − 4, 0.5 + 2 − 1) = (0, 1.5);
        // out = (0.1, 1.5) → · σ + μ = (0.1, 1.75).
        let d = tiny(None).delta(&[3.0, 4.0]).unwrap();
        assert!((d[0] - 0.1).abs() < 1e-6 && (d[1] - 1.75).abs() < 1e-6, "{d:?}");
        let r = tiny(Some((0, 2))).delta(&[3.0, 4.0]).unwrap();
        assert!((r[0] - (0.1 - 3.0)).abs() < 1e-6 && (r[1] - (1.75 - 4.0)).abs() < 1e-6, "{r:?}");
    }

    #[test]
    fn refuses_bad_shapes_and_values() {
        let l = Layer { weight: vec![1.0; 3], bias: vec![0.0; 2] };
        let e = MotorPolicy::new(vec![l], [vec![0.0; 2], vec![1.0; 2], vec![0.0; 2], vec![1.0; 2]], Activation::Relu, None).unwrap_err();
        assert!(e.message.contains("layer 0 weight"), "{}", e.message);
        let l = Layer { weight: vec![1.0; 4], bias: vec![0.0; 2] };
        let e = MotorPolicy::new(vec![l.clone()], [vec![0.0; 2], vec![0.0; 2], vec![0.0; 2], vec![1.0; 2]], Activation::Relu, None).unwrap_err();
        assert!(e.message.contains("input std[0]"), "{}", e.message);
        let e = MotorPolicy::new(vec![l], [vec![0.0; 2], vec![1.0; 2], vec![0.0; 2], vec![1.0; 2]], Activation::Relu, Some((1, 3))).unwrap_err();
        assert!(e.message.contains("current columns"), "{}", e.message);
        assert!(tiny(None).delta(&[1.0]).unwrap_err().message.contains("input length"));
        assert!(Activation::parse("gelu").unwrap_err().message.contains("'gelu'"));
    }
}
