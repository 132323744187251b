//! `#[derive(Variables)]`: an FMU's variables declared once, as the fields of typed structs.
//!
//! Used through `fmi2cs` (`fmi2cs::Variables`), which documents the attributes. One struct field
//! is one FMI scalar variable (an array field `[T; N]` is N of them, named `name_1` .. `name_N`;
//! a `#[fmi(flatten)]` field is a nested group). From the struct the derive emits the variable
//! table (names, types, causality, start values, ranges, units, the `///` doc as the
//! description), the reading from and writing to an `fmi2cs::Io`, `Default` from the `start`
//! values, and the value-reference offset of every nested group. The description is the doc's
//! first paragraph; later paragraphs document the Rust field only.

use proc_macro::TokenStream;
use proc_macro2::{Span, TokenStream as Ts};
use quote::quote;
use syn::{
    parse_macro_input, spanned::Spanned, Attribute, Data, DeriveInput, Error, Expr, Fields, Ident,
    LitStr, Type,
};

/// Declares the fields of a struct as FMI variables; see `fmi2cs::Variables`.
#[proc_macro_derive(Variables, attributes(fmi))]
pub fn derive_variables(input: TokenStream) -> TokenStream {
    let input = parse_macro_input!(input as DeriveInput);
    expand(&input)
        .unwrap_or_else(Error::into_compile_error)
        .into()
}

/// What the struct's fields are, unless a field says otherwise.
#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Parameter,
    Input,
    Output,
    /// Only nested groups: the model's whole table.
    Group,
}

struct StructAttrs {
    kind: Kind,
    default: bool,
}

#[derive(Default)]
struct FieldAttrs {
    start: Option<Expr>,
    min: Option<Expr>,
    max: Option<Expr>,
    unit: Option<LitStr>,
    name: Option<LitStr>,
    variability: Option<LitStr>,
    causality: Option<LitStr>,
    flatten: bool,
    prefix: Option<LitStr>,
    default: Option<Expr>,
}

/// The FMI base type of a scalar field and how it converts to and from `f64`.
#[derive(Clone, Copy)]
enum Scalar {
    Real,
    Integer,
    Size,
    Boolean,
}

enum Shape {
    One(Scalar),
    Array(Scalar, Expr),
    Nested(Type),
}

fn struct_attrs(attrs: &[Attribute]) -> syn::Result<StructAttrs> {
    let mut kind = None;
    let mut default = false;
    for attr in attrs.iter().filter(|a| a.path().is_ident("fmi")) {
        attr.parse_nested_meta(|meta| {
            let k = match meta.path.get_ident().map(|i| i.to_string()).as_deref() {
                Some("parameter") => Kind::Parameter,
                Some("input") => Kind::Input,
                Some("output") => Kind::Output,
                Some("group") => Kind::Group,
                Some("default") => {
                    default = true;
                    return Ok(());
                }
                _ => {
                    return Err(
                        meta.error("expected one of parameter, input, output, group, default")
                    )
                }
            };
            kind = Some(k);
            Ok(())
        })?;
    }
    let kind = kind.ok_or_else(|| {
        Error::new(
            Span::call_site(),
            "#[derive(Variables)] needs #[fmi(parameter | input | output | group)] on the struct",
        )
    })?;
    Ok(StructAttrs { kind, default })
}

fn field_attrs(attrs: &[Attribute]) -> syn::Result<FieldAttrs> {
    let mut f = FieldAttrs::default();
    for attr in attrs.iter().filter(|a| a.path().is_ident("fmi")) {
        attr.parse_nested_meta(|meta| {
            let key = meta
                .path
                .get_ident()
                .map(|i| i.to_string())
                .unwrap_or_default();
            match key.as_str() {
                "flatten" => f.flatten = true,
                "start" => f.start = Some(meta.value()?.parse()?),
                "min" => f.min = Some(meta.value()?.parse()?),
                "max" => f.max = Some(meta.value()?.parse()?),
                "default" => f.default = Some(meta.value()?.parse()?),
                "unit" => f.unit = Some(meta.value()?.parse()?),
                "name" => f.name = Some(meta.value()?.parse()?),
                "variability" => f.variability = Some(meta.value()?.parse()?),
                "causality" => f.causality = Some(meta.value()?.parse()?),
                "prefix" => f.prefix = Some(meta.value()?.parse()?),
                _ => return Err(meta.error(format!("unknown fmi attribute `{key}`"))),
            }
            Ok(())
        })?;
    }
    Ok(f)
}

/// The first paragraph of the `///` doc of an item, as one line: the variable's description.
/// Later paragraphs (after a blank `///` line) document the Rust field only.
fn doc_text(attrs: &[Attribute]) -> String {
    let mut lines = Vec::new();
    for attr in attrs.iter().filter(|a| a.path().is_ident("doc")) {
        if let syn::Meta::NameValue(nv) = &attr.meta {
            if let Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Str(s),
                ..
            }) = &nv.value
            {
                lines.push(s.value().trim().to_string());
            }
        }
    }
    lines
        .iter()
        .skip_while(|l| l.is_empty())
        .take_while(|l| !l.is_empty())
        .cloned()
        .collect::<Vec<_>>()
        .join(" ")
}

fn scalar_of(ty: &Type) -> Option<Scalar> {
    let Type::Path(p) = ty else { return None };
    let id = p.path.get_ident()?.to_string();
    match id.as_str() {
        "f64" => Some(Scalar::Real),
        "i32" => Some(Scalar::Integer),
        "usize" => Some(Scalar::Size),
        "bool" => Some(Scalar::Boolean),
        _ => None,
    }
}

fn shape_of(ty: &Type, flatten: bool) -> syn::Result<Shape> {
    if flatten {
        return Ok(Shape::Nested(ty.clone()));
    }
    if let Some(s) = scalar_of(ty) {
        return Ok(Shape::One(s));
    }
    if let Type::Array(a) = ty {
        if let Some(s) = scalar_of(&a.elem) {
            return Ok(Shape::Array(s, a.len.clone()));
        }
    }
    Err(Error::new(
        ty.span(),
        "an FMI variable is f64, i32, usize, bool or an array of them; mark a nested group \
         #[fmi(flatten)]",
    ))
}

fn var_type(s: Scalar) -> Ts {
    match s {
        Scalar::Real => quote!(::fmi2cs::VarType::Real),
        Scalar::Integer | Scalar::Size => quote!(::fmi2cs::VarType::Integer),
        Scalar::Boolean => quote!(::fmi2cs::VarType::Boolean),
    }
}

fn to_f64(s: Scalar, v: Ts) -> Ts {
    match s {
        Scalar::Real => quote!(#v),
        Scalar::Integer | Scalar::Size => quote!((#v) as f64),
        Scalar::Boolean => quote!(if #v { 1.0 } else { 0.0 }),
    }
}

fn read_one(s: Scalar, vr: Ts) -> Ts {
    match s {
        Scalar::Real => quote!(io.real((#vr) as ::fmi2cs::ValueRef)),
        Scalar::Integer => quote!(io.integer((#vr) as ::fmi2cs::ValueRef)),
        Scalar::Size => quote!(io.integer((#vr) as ::fmi2cs::ValueRef).max(0) as usize),
        Scalar::Boolean => quote!(io.boolean((#vr) as ::fmi2cs::ValueRef)),
    }
}

fn write_one(s: Scalar, vr: Ts, v: Ts) -> Ts {
    match s {
        Scalar::Real => quote!(io.set_real((#vr) as ::fmi2cs::ValueRef, #v)),
        Scalar::Integer => quote!(io.set_integer((#vr) as ::fmi2cs::ValueRef, #v)),
        Scalar::Size => quote!(io.set_integer((#vr) as ::fmi2cs::ValueRef, (#v) as i32)),
        Scalar::Boolean => quote!(io.set_boolean((#vr) as ::fmi2cs::ValueRef, #v)),
    }
}

fn causality_of(kind: Kind, over: &Option<LitStr>) -> syn::Result<Ts> {
    let name = match over {
        Some(l) => l.value(),
        None => match kind {
            Kind::Parameter => "parameter".into(),
            Kind::Input => "input".into(),
            Kind::Output => "output".into(),
            Kind::Group => {
                return Err(Error::new(
                    Span::call_site(),
                    "a field of an #[fmi(group)] struct must be #[fmi(flatten)]",
                ))
            }
        },
    };
    Ok(match name.as_str() {
        "parameter" => quote!(::fmi2cs::Causality::Parameter),
        "input" => quote!(::fmi2cs::Causality::Input),
        "output" => quote!(::fmi2cs::Causality::Output),
        "local" => quote!(::fmi2cs::Causality::Local),
        _ => {
            return Err(Error::new(
                over.as_ref().map_or(Span::call_site(), |l| l.span()),
                "causality is parameter, input, output or local",
            ))
        }
    })
}

fn variability_of(over: &Option<LitStr>) -> syn::Result<Ts> {
    let Some(l) = over else {
        return Ok(quote!(::core::option::Option::None));
    };
    let v = match l.value().as_str() {
        "constant" => quote!(Constant),
        "fixed" => quote!(Fixed),
        "tunable" => quote!(Tunable),
        "discrete" => quote!(Discrete),
        "continuous" => quote!(Continuous),
        _ => {
            return Err(Error::new(
                l.span(),
                "variability is constant, fixed, tunable, discrete or continuous",
            ))
        }
    };
    Ok(quote!(::core::option::Option::Some(::fmi2cs::Variability::#v)))
}

fn opt_f64(e: &Option<Expr>) -> Ts {
    match e {
        Some(e) => quote!(::core::option::Option::Some((#e) as f64)),
        None => quote!(::core::option::Option::None),
    }
}

fn upper_ident(id: &Ident) -> Ident {
    Ident::new(&id.to_string().to_uppercase(), id.span())
}

fn expand(input: &DeriveInput) -> syn::Result<Ts> {
    let sattrs = struct_attrs(&input.attrs)?;
    let Data::Struct(data) = &input.data else {
        return Err(Error::new(
            input.span(),
            "#[derive(Variables)] is for structs",
        ));
    };
    let Fields::Named(fields) = &data.fields else {
        return Err(Error::new(
            input.span(),
            "#[derive(Variables)] needs named fields",
        ));
    };
    let ident = &input.ident;

    let mut count = quote!(0usize);
    let mut declare = Vec::new();
    let mut read = Vec::new();
    let mut write = Vec::new();
    let mut defaults = Vec::new();
    let mut offsets = Vec::new();
    // For an input group of Reals: reading the inputs' first time derivatives instead.
    let mut derivs = Vec::new();
    let mut all_real = sattrs.kind == Kind::Input;
    for field in &fields.named {
        let fid = field.ident.as_ref().expect("named field");
        let fa = field_attrs(&field.attrs)?;
        let flatten = fa.flatten || sattrs.kind == Kind::Group;
        let shape = shape_of(&field.ty, flatten)?;
        let doc = doc_text(&field.attrs);
        let off = count.clone();
        let name = fa
            .name
            .as_ref()
            .map_or_else(|| fid.to_string(), LitStr::value);
        match &shape {
            Shape::Nested(ty) => {
                let prefix = fa.prefix.as_ref().map_or_else(String::new, LitStr::value);
                // A prefixed group's doc heads its variables' descriptions (the upper rail's
                // stages, say); an unprefixed group (a model's layout) adds nothing.
                let ctx = if prefix.is_empty() {
                    String::new()
                } else {
                    doc.clone()
                };
                declare.push(quote! {
                    {
                        let prefix = ::std::format!("{}{}", prefix, #prefix);
                        let context = if #ctx.is_empty() { context } else { #ctx };
                        match start {
                            ::core::option::Option::Some(s) => <#ty as ::fmi2cs::Variables>::declare(
                                ::core::option::Option::Some(&s.#fid), &prefix, context, out),
                            ::core::option::Option::None => {
                                let d = <#ty as ::fmi2cs::Variables>::defaults();
                                <#ty as ::fmi2cs::Variables>::declare(d.as_ref(), &prefix, context, out)
                            }
                        }
                    }
                });
                read.push(quote!(#fid: <#ty as ::fmi2cs::Variables>::read(io, base + #off)));
                all_real = false;
                write.push(quote!(::fmi2cs::Variables::write(&self.#fid, io, base + #off)));
                let upper = upper_ident(fid);
                let doc = format!("Value reference of the first variable of `{fid}`.");
                offsets.push(quote!(#[doc = #doc] pub const #upper: usize = #off;));
                if sattrs.default {
                    let d = fa.default.as_ref().map_or_else(
                        || quote!(::core::default::Default::default()),
                        |e| quote!(#e),
                    );
                    defaults.push(quote!(#fid: #d));
                }
                count = quote!(#count + <#ty as ::fmi2cs::Variables>::COUNT);
            }
            Shape::One(s) | Shape::Array(s, _) => {
                let ty = var_type(*s);
                let causality = causality_of(sattrs.kind, &fa.causality)?;
                let variability = variability_of(&fa.variability)?;
                let (min, max) = (opt_f64(&fa.min), opt_f64(&fa.max));
                let unit = fa.unit.as_ref().map_or_else(String::new, LitStr::value);
                if sattrs.default {
                    let Some(st) = &fa.start else {
                        return Err(Error::new(
                            fid.span(),
                            "#[fmi(default)] structs give every variable a `start`",
                        ));
                    };
                    defaults.push(quote!(#fid: #st));
                }
                if let Shape::Array(_, len) = &shape {
                    let start = to_f64(*s, quote!(s.#fid[i]));
                    declare.push(quote! {
                        for i in 0..(#len) {
                            ::fmi2cs::declare::declare_scalar(out, ::fmi2cs::declare::ScalarDecl {
                                ty: #ty, causality: #causality, variability: #variability,
                                name: #name, index: ::core::option::Option::Some(i + 1), prefix,
                                start: start.map(|s| #start), min: #min, max: #max, unit: #unit,
                                description: #doc,
                                context,
                            });
                        }
                    });
                    let r = read_one(*s, quote!(base + #off + i));
                    read.push(quote!(#fid: ::core::array::from_fn(|i| #r)));
                    all_real &= matches!(s, Scalar::Real);
                    derivs.push(quote!(#fid: ::core::array::from_fn(|i| {
                        io.derivative((base + #off + i) as ::fmi2cs::ValueRef)
                    })));
                    let w = write_one(*s, quote!(base + #off + i), quote!(self.#fid[i]));
                    write.push(quote!(for i in 0..(#len) { #w; }));
                    count = quote!(#count + (#len));
                } else {
                    let start = to_f64(*s, quote!(s.#fid));
                    declare.push(quote! {
                        ::fmi2cs::declare::declare_scalar(out, ::fmi2cs::declare::ScalarDecl {
                            ty: #ty, causality: #causality, variability: #variability,
                            name: #name, index: ::core::option::Option::None, prefix,
                            start: start.map(|s| #start), min: #min, max: #max, unit: #unit,
                            description: #doc,
                            context,
                        });
                    });
                    let r = read_one(*s, quote!(base + #off));
                    read.push(quote!(#fid: #r));
                    all_real &= matches!(s, Scalar::Real);
                    derivs.push(quote!(#fid: io.derivative((base + #off) as ::fmi2cs::ValueRef)));
                    let w = write_one(*s, quote!(base + #off), quote!(self.#fid));
                    write.push(quote!(#w));
                    count = quote!(#count + 1);
                }
            }
        }
    }

    let (impl_g, ty_g, where_g) = input.generics.split_for_impl();
    let default_impl = if sattrs.default {
        quote! {
            impl #impl_g ::core::default::Default for #ident #ty_g #where_g {
                fn default() -> Self {
                    Self { #(#defaults),* }
                }
            }
        }
    } else {
        quote!()
    };
    let defaults_fn = if sattrs.default {
        quote! {
            fn defaults() -> ::core::option::Option<Self> {
                ::core::option::Option::Some(::core::default::Default::default())
            }
        }
    } else {
        quote!()
    };
    let derivatives_fn = if all_real {
        quote! {
            /// The first time derivatives of these inputs, as the master set them with
            /// `fmi2SetRealInputDerivatives` (0 where it set none), in the shape of the inputs.
            pub fn read_derivatives(io: &::fmi2cs::Io, base: usize) -> Self {
                Self { #(#derivs),* }
            }
        }
    } else {
        quote!()
    };
    Ok(quote! {
        impl #impl_g ::fmi2cs::Variables for #ident #ty_g #where_g {
            const COUNT: usize = #count;

            #[allow(unused_variables)]
            fn declare(
                start: ::core::option::Option<&Self>,
                prefix: &str,
                context: &str,
                out: &mut ::std::vec::Vec<::fmi2cs::Variable>,
            ) {
                #(#declare)*
            }

            #[allow(unused_variables)]
            fn read(io: &::fmi2cs::Io, base: usize) -> Self {
                Self { #(#read),* }
            }

            #[allow(unused_variables)]
            fn write(&self, io: &mut ::fmi2cs::Io, base: usize) {
                #(#write;)*
            }

            fn table() -> &'static [::fmi2cs::Variable] {
                // In static memory, not on the heap: an FMU library that a master unloads
                // (dlclose) leaves nothing behind (the names it builds are interned likewise).
                static TABLE: ::std::sync::OnceLock<
                    [::fmi2cs::Variable; <#ident as ::fmi2cs::Variables>::COUNT],
                > = ::std::sync::OnceLock::new();
                TABLE.get_or_init(|| {
                    let mut out = ::std::vec::Vec::new();
                    let d = <Self as ::fmi2cs::Variables>::defaults();
                    <Self as ::fmi2cs::Variables>::declare(d.as_ref(), "", "", &mut out);
                    ::core::array::from_fn(|i| out[i])
                })
            }

            #defaults_fn
        }

        impl #impl_g #ident #ty_g #where_g {
            #(#offsets)*
            #derivatives_fn
        }

        #default_impl
    })
}
